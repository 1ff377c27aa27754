// Text hardening (issue #18 item 5), through the built `relevo` as a user runs it: duplicate JSON keys
// are errors naming the second occurrence's JSON pointer, bytes after the document (after a NUL, a
// second document) are errors with the byte offset, control characters from a file (keys, node
// types, file names) are printed escaped so they cannot forge lines or terminal sequences, at most 100
// diagnostics are printed followed by one "… and N more" line with the exit code unchanged, and the
// numeric guards' warnings reach `relevo validate` (exit 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;
using relevo::test::TempDir;
using relevo::test::writeBytes;

using CliRun = relevo::test::CommandResult;
using relevo::test::shellQuote;

// relevo ARGS run in dir (messages then carry the bare file name).
CliRun relevo(const fs::path& dir, const std::string& args) {
    return relevo::test::runShellIn(dir.string(), shellQuote(RELEVO_BINARY) + " " + args);
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A valid preset: noise → output. `extraTop` goes in the top-level object, `extraNode` in the noise
// node, `extraParams` in its params, `extraSettings` in settings, `extraEditor` in editor.
struct PresetText {
    std::string extraTop, extraNode, extraParams, extraSettings, extraEditor;
    std::string nodeType = "noise";
    std::string str() const {
        return "{\"format\": \"relevo-material\", \"version\": 1, " + extraTop +
               "\"nodes\": [{\"id\": 1, \"type\": \"" + nodeType + "\", " + extraNode + "\"params\": {\"frequency\": 2.0" +
               extraParams + "}}, {\"id\": 2, \"type\": \"output\", \"params\": {}}],\n"
               "\"links\": [{\"from\": {\"node\": 1, \"pin\": \"out\"}, \"to\": {\"node\": 2, \"pin\": \"displacement\"}}],\n"
               "\"settings\": {\"heightScale\": 0.5" + extraSettings + "},\n"
               "\"editor\": {\"nodes\": {\"1\": [0, 0]" + extraEditor + "}}}\n";
    }
};

CliRun validateText(const TempDir& dir, const std::string& name, const std::string& text) {
    writeBytes(dir.path() / name, text);
    return relevo(dir.path(), "validate " + shellQuote(name));
}

TEST(TextHardening, ValidPresetStillValidates) {
    TempDir dir;
    const CliRun r = validateText(dir, "fine.json", PresetText{}.str());
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "fine.json: ok (2 nodes, 1 links)")) << r.out;
}

// Item 1: nlohmann's DOM keeps the last of two equal keys silently; Relevo refuses the file and names
// the JSON pointer of the second occurrence.
TEST(TextHardening, DuplicateKeysAreErrorsWithTheirPointer) {
    TempDir dir;
    struct Case {
        const char* name;
        PresetText text;
        const char* expected;
    };
    std::vector<Case> cases;
    PresetText top;
    top.extraTop = "\"version\": 1, ";
    cases.push_back({"top.json", top, "top.json:/version: error: duplicate key 'version'"});
    PresetText node;
    node.extraNode = "\"id\": 7, ";
    cases.push_back({"node.json", node, "node.json:/nodes/0/id: error: duplicate key 'id'"});
    PresetText params;
    params.extraParams = ", \"frequency\": 3.0";
    cases.push_back({"params.json", params, "params.json:/nodes/0/params/frequency: error: duplicate key 'frequency'"});
    PresetText settings;
    settings.extraSettings = ", \"heightScale\": 0.7";
    cases.push_back({"settings.json", settings, "settings.json:/settings/heightScale: error: duplicate key 'heightScale'"});
    PresetText escaped;  // the pointer escapes '/' and '~' (RFC 6901)
    escaped.extraTop = "\"a/b~c\": 1, \"a/b~c\": 2, ";
    cases.push_back({"escaped.json", escaped, "escaped.json:/a~1b~0c: error: duplicate key 'a/b~c'"});
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const CliRun r = validateText(dir, c.name, c.text.str());
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_TRUE(contains(r.out, c.expected)) << r.out;
        EXPECT_FALSE(contains(r.out, ": ok (")) << r.out;
    }
    // In a link (an array element inside an array element) and a third occurrence reported too.
    const std::string linkDup =
        "{\"format\": \"relevo-material\", \"version\": 1, \"nodes\": [{\"id\": 1, \"type\": \"noise\"}, {\"id\": 2, "
        "\"type\": \"output\"}], \"links\": [{\"from\": {\"node\": 1, \"pin\": \"out\"}, \"to\": {\"node\": 2, \"pin\": "
        "\"displacement\", \"pin\": \"displacement\", \"pin\": \"displacement\"}}]}";
    const CliRun r = validateText(dir, "link.json", linkDup);
    EXPECT_EQ(r.exitCode, 1) << r.out;
    std::size_t count = 0;
    for (const std::string& l : lines(r.out)) count += l == "link.json:/links/0/to/pin: error: duplicate key 'pin'";
    EXPECT_EQ(count, 2u) << r.out;
    // format refuses it too, and leaves the file as it was.
    const std::string before = relevo::test::readBytes(dir.path() / "link.json");
    EXPECT_EQ(relevo(dir.path(), "format link.json").exitCode, 1);
    EXPECT_EQ(relevo::test::readBytes(dir.path() / "link.json"), before);
}

// Editor state is cosmetic: a duplicate there is a warning (as every editor problem), not an error.
TEST(TextHardening, DuplicateKeyInEditorIsAWarning) {
    TempDir dir;
    PresetText t;
    t.extraEditor = ", \"1\": [5, 5]";
    const CliRun r = validateText(dir, "editor.json", t.str());
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "editor.json:/editor/nodes/1: warning: duplicate key '1'")) << r.out;
}

// Item 2: nlohmann's lexer ends the input at a NUL byte; what follows was accepted silently.
TEST(TextHardening, BytesAfterTheDocumentAreErrorsWithTheOffset) {
    TempDir dir;
    const std::string valid = PresetText{}.str();
    {
        const CliRun r = validateText(dir, "nul.json", valid + std::string(1, '\0') + "{\"format\": 2}");
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_TRUE(contains(r.out, "bytes after the JSON document, from byte offset " + std::to_string(valid.size()) +
                                        " (a NUL byte, then 13 more bytes)"))
            << r.out;
    }
    {
        const CliRun r = validateText(dir, "lone_nul.json", valid + std::string(1, '\0'));
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_TRUE(contains(r.out, "from byte offset " + std::to_string(valid.size()) + " (a NUL byte, then 0 more bytes)")) << r.out;
    }
    {
        // A second document right after the first: the offset is where it starts.
        const std::string first = valid.substr(0, valid.size() - 1);  // without the newline
        const CliRun r = validateText(dir, "two.json", first + valid);
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_TRUE(contains(r.out, "bytes after the JSON document, from byte offset " + std::to_string(first.size()))) << r.out;
    }
    {
        const CliRun r = validateText(dir, "spaces.json", valid + " \n\t\r\n");  // whitespace is not content
        EXPECT_EQ(r.exitCode, 0) << r.out;
    }
}

// Item 3: text from a file is printed with control characters escaped, so an unknown key holding a
// newline cannot print a line of its own (a forged "ok"), nor ESC a terminal sequence.
TEST(TextHardening, ControlCharactersFromTheFileArePrintedEscaped) {
    TempDir dir;
    PresetText forged;
    forged.extraTop = "\"x\\nforged.json: ok (2 nodes, 1 links)\": 1, ";
    CliRun r = validateText(dir, "forged.json", forged.str());
    EXPECT_EQ(r.exitCode, 1) << r.out;
    for (const std::string& l : lines(r.out)) EXPECT_NE(l.rfind("forged.json: ok", 0), 0u) << "a forged line:\n" << r.out;
    EXPECT_TRUE(contains(r.out, "forged.json:/x\\nforged.json: ok (2 nodes, 1 links): error: unknown key 'x\\nforged.json: ok (2 nodes, 1 links)'"))
        << r.out;
    EXPECT_EQ(lines(r.out).size(), 1u) << r.out;

    PresetText esc;  // ESC (a colour), BEL, DEL and the 8-bit CSI U+009B in a node type
    esc.nodeType = "\\u001b[31mred\\u0007\\u007f\\u009b2J";
    r = validateText(dir, "esc.json", esc.str());
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "unknown node type '\\x1b[31mred\\x07\\x7f\\u009b2J'")) << r.out;
    for (char c : r.out) EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 || c == '\n') << "raw control byte in:\n" << r.out;
    EXPECT_FALSE(contains(r.out, "\xc2\x9b")) << r.out;

    PresetText param;  // in a parameter name, and a tab and CR
    param.extraParams = ", \"fr\\te\\rq\": 1";
    r = validateText(dir, "param.json", param.str());
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "param.json:/nodes/0/params/fr\\te\\rq: error: node type 'noise' has no parameter 'fr\\te\\rq'")) << r.out;

    // A file name with a newline and an ESC: escaped where it is printed, the message still one line.
    const std::string name = "bad\nname\x1b[0m.json";
    writeBytes(dir.path() / name, "{\"format\": \"relevo-material\"");
    r = relevo(dir.path(), "validate " + shellQuote(name));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    ASSERT_EQ(lines(r.out).size(), 1u) << r.out;
    EXPECT_EQ(r.out.rfind("bad\\nname\\x1b[0m.json:", 0), 0u) << r.out;
}

// The escaping itself (core/diagnostic.h), in process.
TEST(TextHardening, EscapingKeepsUtf8AndEscapesControls) {
    using relevo::escapeControlCharacters;
    EXPECT_EQ(escapeControlCharacters("a\nb\r\t\x1b[1m\x7f\x01"), "a\\nb\\r\\t\\x1b[1m\\x7f\\x01");
    EXPECT_EQ(escapeControlCharacters(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(escapeControlCharacters("≠ → é 𝄞"), "≠ → é 𝄞");  // other UTF-8 is kept
    EXPECT_EQ(escapeControlCharacters("\xc2\x9b\xc2\x85\xc2\xa0"), "\\u009b\\u0085\xc2\xa0");  // C1 escaped, NBSP kept
    EXPECT_EQ(escapeControlCharacters("\xff" "a" "\xc3"), "\\xffa\\xc3");  // not UTF-8 (file names): bytes
    EXPECT_EQ(escapeControlCharacters("\xc0\xaf"), "\\xc0\\xaf");            // an overlong '/'
    const relevo::Diagnostic d =
        relevo::Diagnostic::error(relevo::ErrorCode::Schema, "unknown key 'a\nb'").inFile("f\n.json").at("/a\nb", 3);
    EXPECT_EQ(relevo::formatDiagnostic(d), "f\\n.json:/a\\nb: error: unknown key 'a\\nb' (node 3)");
}

// A preset with `unknown` unknown top-level keys (an error each) and `stale` editor positions for
// nodes that do not exist (a warning each).
std::string manyProblems(int unknown, int stale) {
    PresetText t;
    for (int i = 0; i < unknown; ++i) t.extraTop += "\"unknown" + std::to_string(i) + "\": 0, ";
    for (int i = 0; i < stale; ++i) t.extraEditor += ", \"" + std::to_string(100 + i) + "\": [0, 0]";
    return t.str();
}

std::size_t countLines(const std::string& out, const std::string& part) {
    std::size_t n = 0;
    for (const std::string& l : lines(out)) n += contains(l, part);
    return n;
}

// Item 4: at most 100 diagnostics, then one line for the rest; the exit code is the diagnostics'.
TEST(TextHardening, AtMostAHundredDiagnosticsArePrinted) {
    TempDir dir;
    writeBytes(dir.path() / "errors.json", manyProblems(250, 0));
    for (const std::string& command : {std::string("validate errors.json"), std::string("format errors.json"),
                                       std::string("eval errors.json --at 0,0,0"), std::string("bounds errors.json")}) {
        SCOPED_TRACE(command);
        const CliRun r = relevo(dir.path(), command);
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_EQ(countLines(r.out, ": error: unknown key 'unknown"), 100u);
        EXPECT_EQ(countLines(r.out, "errors.json: … and 150 more (150 errors, 0 warnings)"), 1u) << r.out.substr(r.out.size() - 300);
        EXPECT_EQ(lines(r.out).size(), 101u);
    }
    // Warnings only: still exit 0 (and ok), the summary counts them.
    writeBytes(dir.path() / "warnings.json", manyProblems(0, 130));
    CliRun r = relevo(dir.path(), "validate warnings.json");
    EXPECT_EQ(r.exitCode, 0) << r.out.substr(0, 400);
    EXPECT_EQ(countLines(r.out, ": warning: position for a node that does not exist"), 100u);
    EXPECT_EQ(countLines(r.out, "warnings.json: … and 30 more (0 errors, 30 warnings)"), 1u);
    EXPECT_TRUE(contains(r.out, "warnings.json: ok (2 nodes, 1 links)"));
    // One error behind 130 warnings: printed first, and exit 1.
    writeBytes(dir.path() / "mixed.json", manyProblems(1, 130));
    r = relevo(dir.path(), "validate mixed.json");
    EXPECT_EQ(r.exitCode, 1);
    const std::vector<std::string> mixed = lines(r.out);
    ASSERT_EQ(mixed.size(), 101u) << r.out.substr(0, 400);
    EXPECT_EQ(mixed[0], "mixed.json:/unknown0: error: unknown key 'unknown0'");
    EXPECT_EQ(mixed[100], "mixed.json: … and 31 more (0 errors, 31 warnings)");
    // Exactly 100: no summary line.
    writeBytes(dir.path() / "hundred.json", manyProblems(100, 0));
    r = relevo(dir.path(), "validate hundred.json");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(lines(r.out).size(), 100u);
    EXPECT_FALSE(contains(r.out, "more ("));
}

// Item 6 through the command line: the numeric guards warn, the preset stays valid (exit 0).
TEST(TextHardening, NumericGuardWarningsReachValidate) {
    TempDir dir;
    const std::string text =
        "{\"format\": \"relevo-material\", \"version\": 1, \"nodes\": [{\"id\": 1, \"type\": \"noise\"}, "
        "{\"id\": 2, \"type\": \"remap\", \"params\": {\"inMin\": 0.1, \"inMax\": 0.10000000000000002}}, "
        "{\"id\": 3, \"type\": \"constant\", \"params\": {\"value\": 0}}, {\"id\": 4, \"type\": \"divide\"}, "
        "{\"id\": 5, \"type\": \"output\"}], \"links\": ["
        "{\"from\": {\"node\": 1, \"pin\": \"out\"}, \"to\": {\"node\": 2, \"pin\": \"x\"}},"
        "{\"from\": {\"node\": 2, \"pin\": \"out\"}, \"to\": {\"node\": 4, \"pin\": \"a\"}},"
        "{\"from\": {\"node\": 3, \"pin\": \"out\"}, \"to\": {\"node\": 4, \"pin\": \"b\"}},"
        "{\"from\": {\"node\": 4, \"pin\": \"out\"}, \"to\": {\"node\": 5, \"pin\": \"displacement\"}}]}";
    const CliRun r = validateText(dir, "guards.json", text);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "guards.json:/nodes/1/params/inMax: warning: remap's inMin 0.1 and inMax 0.10000000000000002 are the same number in float32")) << r.out;
    EXPECT_TRUE(contains(r.out, "guards.json:/nodes/3: warning: divide's input 'b' is linked from constant node 3 whose 'value' is 0")) << r.out;
    EXPECT_TRUE(contains(r.out, "(node 4)")) << r.out;
    EXPECT_TRUE(contains(r.out, "guards.json: ok (5 nodes, 4 links)")) << r.out;
}

}  // namespace
