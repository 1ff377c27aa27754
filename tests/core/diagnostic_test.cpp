// Error codes: each kind of problem comes out of the loader, the validator and the file readers with
// its ErrorCode (what callers tell problems apart by), and the printed format is unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "core/atomic_file.h"
#include "core/graph_builder.h"
#include "core/limits.h"
#include "core/preset.h"
#include "core/result.h"
#include "core/validate.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;
using test::hasErrorCode;

// The codes of the errors the loader and then validation give for preset text, as `relevo validate` runs them.
std::vector<ErrorCode> errorCodes(const std::string& text) {
    PresetLoad load = parsePreset(text, "t.json");
    Diagnostics all = load.diagnostics;
    if (load.preset) {
        const ValidatedGraph v = validate(load.preset->graph);
        all.insert(all.end(), v.diagnostics.begin(), v.diagnostics.end());
    }
    std::vector<ErrorCode> codes;
    for (const Diagnostic& d : all)
        if (d.severity == Severity::Error) codes.push_back(d.code);
    return codes;
}

std::string preset(const std::string& nodes, const std::string& links) {
    return R"({"format": "relevo-material", "version": 1, "nodes": [)" + nodes + R"(], "links": [)" + links + "]}";
}

std::string link(int from, const std::string& out, int to, const std::string& in) {
    return R"({"from": {"node": )" + std::to_string(from) + R"(, "pin": ")" + out + R"("}, "to": {"node": )" + std::to_string(to) +
           R"(, "pin": ")" + in + R"("}})";
}

TEST(ErrorCodes, ATypeMismatch) {
    // position (vec3) into the output's float displacement.
    const auto codes = errorCodes(preset(R"({"id": 1, "type": "position"}, {"id": 2, "type": "output"})", link(1, "out", 2, "displacement")));
    EXPECT_EQ(codes, std::vector<ErrorCode>{ErrorCode::TypeMismatch});
}

TEST(ErrorCodes, ACycle) {
    const auto codes = errorCodes(preset(R"({"id": 1, "type": "sin"}, {"id": 2, "type": "output"})",
                                         link(1, "out", 1, "x") + ", " + link(1, "out", 2, "displacement")));
    EXPECT_EQ(codes, std::vector<ErrorCode>{ErrorCode::Cycle});
}

TEST(ErrorCodes, AMissingInput) {
    const auto codes = errorCodes(preset(R"({"id": 1, "type": "output"})", ""));
    EXPECT_EQ(codes, std::vector<ErrorCode>{ErrorCode::MissingInput});
}

TEST(ErrorCodes, AnUnknownNodeType) {
    const auto codes = errorCodes(preset(R"({"id": 1, "type": "wobble"}, {"id": 2, "type": "output"})", ""));
    ASSERT_FALSE(codes.empty());
    EXPECT_EQ(codes.front(), ErrorCode::UnknownNodeType);
    // The same graph built in memory: validation says the same.
    Graph g;
    g.nodes.push_back({1, "wobble", {}});
    EXPECT_TRUE(hasErrorCode(validate(g).diagnostics, ErrorCode::UnknownNodeType));
}

TEST(ErrorCodes, AParseError) {
    EXPECT_EQ(errorCodes(R"({"format": "relevo-material", "version": )"), std::vector<ErrorCode>{ErrorCode::Syntax});
    EXPECT_EQ(errorCodes("\xff\xfe"), std::vector<ErrorCode>{ErrorCode::Syntax});  // not UTF-8
    // A complete document and more: told by parsing, not by the library's message.
    const PresetLoad twice = parsePreset(preset(R"({"id": 1, "type": "output"})", "") + " {}", "t.json");
    ASSERT_EQ(twice.diagnostics.size(), 1u);
    EXPECT_EQ(twice.diagnostics[0].code, ErrorCode::Syntax);
    EXPECT_NE(twice.diagnostics[0].message.find("bytes after the JSON document"), std::string::npos) << twice.diagnostics[0].message;
    const PresetLoad cut = parsePreset(R"({"format": "relevo-material")", "t.json");
    ASSERT_EQ(cut.diagnostics.size(), 1u);
    EXPECT_EQ(cut.diagnostics[0].message.find("bytes after"), std::string::npos) << cut.diagnostics[0].message;
}

TEST(ErrorCodes, ATooLargeFile) {
    test::TempDir dir;
    const fs::path big = dir.path() / "big.json";
    std::ofstream(big) << std::string(limits::kPresetFileBytes + 1, ' ');
    const PresetLoad load = loadPresetFile(big.string());
    ASSERT_EQ(load.diagnostics.size(), 1u);
    EXPECT_EQ(load.diagnostics[0].code, ErrorCode::FileTooLarge);
    EXPECT_EQ(load.diagnostics[0].file, big.string());
    EXPECT_TRUE(test::failedWith(readFile(big.string(), 16), ErrorCode::FileTooLarge));
    // Text past the limit that never came from a file.
    EXPECT_EQ(errorCodes(std::string(limits::kPresetFileBytes + 1, ' ')), std::vector<ErrorCode>{ErrorCode::FileTooLarge});
    // And the neighbours: no file, a folder.
    EXPECT_EQ(loadPresetFile((dir.path() / "none.json").string()).diagnostics.at(0).code, ErrorCode::FileMissing);
    EXPECT_EQ(loadPresetFile(dir.path().string()).diagnostics.at(0).code, ErrorCode::NotRegularFile);
}

TEST(ErrorCodes, AnOutOfRangeParameter) {
    // noise's frequency is in [0, 1000]: from a file and in an edited graph.
    const auto codes = errorCodes(preset(R"({"id": 1, "type": "noise", "params": {"frequency": 5000}}, {"id": 2, "type": "output"})",
                                         link(1, "out", 2, "displacement")));
    EXPECT_EQ(codes, std::vector<ErrorCode>{ErrorCode::ParamRange});
    Graph g = thesisLumpy();
    g.nodes[0].params["frequency"] = ParamValue::makeFloat(5000);
    EXPECT_TRUE(hasErrorCode(validate(g).diagnostics, ErrorCode::ParamRange));
    // A value of the wrong JSON type is a schema problem, not a range one.
    EXPECT_EQ(errorCodes(preset(R"({"id": 1, "type": "noise", "params": {"frequency": "high"}}, {"id": 2, "type": "output"})",
                                link(1, "out", 2, "displacement"))),
              std::vector<ErrorCode>{ErrorCode::Schema});
}

TEST(ErrorCodes, TheRestOfTheGraphsProblems) {
    EXPECT_EQ(errorCodes(preset(R"({"id": 1, "type": "noise"})", "")), std::vector<ErrorCode>{ErrorCode::Output});
    // A link from nowhere, and so the input it was for is missing.
    EXPECT_EQ(errorCodes(preset(R"({"id": 1, "type": "output"})", link(7, "out", 1, "displacement"))),
              (std::vector<ErrorCode>{ErrorCode::Link, ErrorCode::MissingInput}));
    EXPECT_EQ(errorCodes(preset(R"({"id": 1, "type": "noise", "params": {"octaves": 3}}, {"id": 2, "type": "output"})",
                                link(1, "out", 2, "displacement"))),
              std::vector<ErrorCode>{ErrorCode::UnknownParam});
    EXPECT_EQ(errorCodes(R"({"format": "something else", "version": 1, "nodes": []})"), std::vector<ErrorCode>{ErrorCode::Schema});
}

TEST(ErrorCodes, ValidationGivesOnlyGraphProblems) {
    // Every diagnostic validate() makes over a spread of broken graphs has a graph code; drawing's do not.
    std::vector<Graph> graphs;
    graphs.emplace_back();
    graphs.push_back(thesisLumpy());
    graphs.back().nodes.push_back({1, "wobble", {}});
    graphs.back().links.push_back({{9, "out"}, {2, "displacement"}});
    Graph mismatch;
    GraphBuilder b(mismatch);
    b.link(b.add("position"), "out", b.add("output"), "displacement");
    graphs.push_back(mismatch);
    for (const Graph& g : graphs)
        for (const Diagnostic& d : validate(g).diagnostics) EXPECT_TRUE(isGraphProblem(d.code)) << formatDiagnostic(d) << " " << d.code;
    for (ErrorCode c : {ErrorCode::Image, ErrorCode::Shader, ErrorCode::Gpu, ErrorCode::NonFinite, ErrorCode::FileIo, ErrorCode::Syntax})
        EXPECT_FALSE(isGraphProblem(c)) << c;
}

TEST(ErrorCodes, EachHasItsOwnName) {
    std::set<std::string_view> names;
    for (int c = 0; c <= static_cast<int>(ErrorCode::Internal); ++c) {
        const std::string_view name = errorCodeName(static_cast<ErrorCode>(c));
        EXPECT_NE(name, "?") << c;
        names.insert(name);
    }
    EXPECT_EQ(names.size(), static_cast<std::size_t>(ErrorCode::Internal) + 1);
}

TEST(Diagnostic, FactoriesAndTheOnePrintedFormat) {
    const Diagnostic d = Diagnostic::error(ErrorCode::ParamRange, "expected number in [0, 1], got 2").inFile("m.json").at("/nodes/0/params/t", 3);
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.code, ErrorCode::ParamRange);
    EXPECT_EQ(formatDiagnostic(d), "m.json:/nodes/0/params/t: error: expected number in [0, 1], got 2 (node 3)");
    EXPECT_EQ(locatedMessage(d), "m.json:/nodes/0/params/t: expected number in [0, 1], got 2");
    const Diagnostic w = Diagnostic::warning(ErrorCode::Shader, "unused\nvariable").inFile("nodes/noise.glsl").atLine(12, 3);
    EXPECT_EQ(formatDiagnostic(w), "nodes/noise.glsl:12:3: warning: unused\\nvariable");
    EXPECT_EQ(locatedMessage(Diagnostic::error(ErrorCode::Internal, "plain")), "plain");
}

TEST(Result, HoldsAValueOrTheDiagnostic) {
    const Result<int> four = 4;
    ASSERT_TRUE(four.ok());
    EXPECT_EQ(*four, 4);
    const Result<int> none = Diagnostic::error(ErrorCode::Limit, "too many");
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().code, ErrorCode::Limit);
    EXPECT_EQ(Result<int>(Diagnostic::error(ErrorCode::Limit, "x")).toOptional(), std::nullopt);
    EXPECT_EQ(Result<int>(5).toOptional(), 5);
    const Status fine;
    EXPECT_TRUE(fine.ok());
    const Status bad = Diagnostic::error(ErrorCode::Edit, "nothing to delete");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().message, "nothing to delete");
}

}  // namespace
}  // namespace relevo

namespace relevo {
namespace {

// #17 item 5: the editor's diagnostics name the node as the canvas does, not by the file's array index.
TEST(NodeDiagnostics, TheEditorsLineNamesTheNodeWithoutTheArrayIndex) {
    const Diagnostic d = Diagnostic::error(ErrorCode::ParamRange, "octaves must be in [1, 16]").at("/nodes/8/params/octaves", 9);
    EXPECT_EQ(formatNodeDiagnostic(d, "Fbm #9"), "Fbm #9 params/octaves: error: octaves must be in [1, 16]");
    EXPECT_EQ(formatNodeDiagnostic(Diagnostic::warning(ErrorCode::Cycle, "cycle").at("/nodes/3", 4), "Add #4"), "Add #4: warning: cycle");
    // Not a node's: as every command prints it.
    const Diagnostic graphWide = Diagnostic::error(ErrorCode::Output, "no material output").at("/nodes", -1);
    EXPECT_EQ(formatNodeDiagnostic(graphWide, ""), formatDiagnostic(graphWide));
    EXPECT_EQ(formatDiagnostic(d), "/nodes/8/params/octaves: error: octaves must be in [1, 16] (node 9)");
}

}  // namespace
}  // namespace relevo
