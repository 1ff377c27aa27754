// Presets: round trips to identical bytes, the editor section kept apart, atomic saving.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/edit_commands.h"
#include "core/graph_builder.h"
#include "core/limits.h"
#include "core/preset.h"
#include "test_support.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;


using relevo::test::TempDir;

std::vector<fs::path> shippedMaterials() {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(test::sourcePath("materials")))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(Preset, ShippedMaterialsLoadValidateAndAreCanonical) {
    const auto files = shippedMaterials();
    EXPECT_GE(files.size(), 8u);
    for (const fs::path& f : files) {
        SCOPED_TRACE(f.string());
        PresetLoad load = loadPresetFile(f.string());
        ASSERT_TRUE(load.preset.has_value());
        EXPECT_TRUE(load.diagnostics.empty());
        EXPECT_TRUE(validate(load.preset->graph).ok);
        // Shipped files are stored in canonical form, so loading and saving gives the same bytes.
        EXPECT_EQ(serializePreset(*load.preset), relevo::test::readBytes(f));
    }
}

TEST(Preset, LoadSaveLoadRoundTripsToIdenticalBytes) {
    Preset p;
    p.description = "round trip: ünïcödé, \"quotes\", and a tab-free line";
    p.graph = thesisMarble();
    p.graph.settings.heightScale = 0.3;
    p.graph.settings.surface = SurfaceKind::Torus;
    p.graph.settings.lightDirection = {0.1, -0.2, 0.97};
    p.graph.findNode(3)->params["gain"] = ParamValue::makeFloat(0.1 + 0.2);  // 0.30000000000000004
    p.editor.nodePositions = {{1, {10.5, -3}}, {12, {400, 1e-3}}};
    p.editor.pan = {12.25, -7};
    p.editor.zoom = 1.5;
    const std::string first = serializePreset(p);
    PresetLoad again = parsePreset(first, "memory");
    ASSERT_TRUE(again.preset.has_value());
    EXPECT_TRUE(again.diagnostics.empty());
    EXPECT_EQ(*again.preset, p);  // nothing lost, doubles exact
    EXPECT_EQ(serializePreset(*again.preset), first);
}

TEST(Preset, EditorStateIsSeparateFromTheMaterial) {
    Preset p;
    p.graph = thesisLumpy();
    const std::string without = serializePreset(p);
    p.editor.nodePositions[1] = {100, 200};
    const std::string with = serializePreset(p);
    // Only the "editor" object differs.
    const auto cut = [](const std::string& s) { return s.substr(0, s.find("\"editor\"")); };
    EXPECT_EQ(cut(without), cut(with));
    EXPECT_NE(without, with);
}

TEST(Preset, EditorProblemsAreWarningsAndDropped) {
    Preset p;
    p.graph = thesisLumpy();
    std::string text = serializePreset(p);
    text.replace(text.find("\"nodes\": {}"), 11, "\"nodes\": {\"1\": [1, 2], \"99\": [0, 0], \"2\": \"left\"}");
    PresetLoad load = parsePreset(text, "f.json");
    ASSERT_TRUE(load.preset.has_value());
    ASSERT_EQ(load.diagnostics.size(), 2u);
    EXPECT_EQ(load.diagnostics[0].severity, Severity::Warning);
    EXPECT_EQ(load.diagnostics[0].pointer, "/editor/nodes/2");  // keys in sorted order
    EXPECT_EQ(load.diagnostics[1].pointer, "/editor/nodes/99");
    EXPECT_EQ(load.preset->editor.nodePositions.size(), 1u);
}

TEST(Preset, MissingParametersTakeDefaultsAndAreWrittenOut) {
    const std::string text = R"({"format": "relevo-material", "version": 1,
      "nodes": [{"id": 1, "type": "fbm"}, {"id": 2, "type": "output"}],
      "links": [{"from": {"node": 1, "pin": "out"}, "to": {"node": 2, "pin": "displacement"}}]})";
    PresetLoad load = parsePreset(text, "m.json");
    ASSERT_TRUE(load.preset.has_value());
    EXPECT_EQ(load.preset->graph.param(load.preset->graph.nodes[0], "octaves").asInt(), 4);
    EXPECT_NE(serializePreset(*load.preset).find("\"octaves\": 4"), std::string::npos);
}

TEST(Preset, MissingFileNamesIt) {
    PresetLoad load = loadPresetFile("/nonexistent/folder/x.json");
    ASSERT_EQ(load.diagnostics.size(), 1u);
    EXPECT_EQ(load.diagnostics[0].file, "/nonexistent/folder/x.json");
    EXPECT_EQ(load.diagnostics[0].code, ErrorCode::FileMissing);
    EXPECT_NE(load.diagnostics[0].message.find("cannot open"), std::string::npos);
}

TEST(Preset, OversizedFileIsRefusedBeforeParsing) {
    TempDir dir;
    const fs::path f = dir.path() / "big.json";
    std::ofstream(f) << std::string(5 * 1024 * 1024, ' ');
    PresetLoad load = loadPresetFile(f.string());
    ASSERT_FALSE(load.preset.has_value());
    EXPECT_TRUE(test::hasErrorCode(load.diagnostics, ErrorCode::FileTooLarge));
    EXPECT_TRUE(test::hasErrorContaining(load.diagnostics, "larger than the limit"));
}

// [SECTION] Atomic saving
Preset sample(double frequency) {
    Preset p;
    p.graph = thesisLumpy();
    p.graph.nodes[0].params["frequency"] = ParamValue::makeFloat(frequency);
    return p;
}

TEST(AtomicSave, WritesAndReplaces) {
    TempDir dir;
    const std::string target = (dir.path() / "m.json").string();
    ASSERT_TRUE(test::succeeded(savePresetFile(sample(2), target)));
    ASSERT_TRUE(test::succeeded(savePresetFile(sample(3), target)));
    EXPECT_EQ(relevo::test::readBytes(target), serializePreset(sample(3)));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1) << "no temporary left";
}

TEST(AtomicSave, FailureBeforeRenameLeavesOldFileIntact) {
    TempDir dir;
    const std::string target = (dir.path() / "m.json").string();
    ASSERT_TRUE(test::succeeded(savePresetFile(sample(2), target)));
    const std::string before = relevo::test::readBytes(target);
    AtomicWriteHooks crash;
    crash.beforeRename = [] { throw std::runtime_error("simulated crash"); };
    EXPECT_THROW((void)savePresetFile(sample(3), target, crash), std::runtime_error);
    EXPECT_EQ(relevo::test::readBytes(target), before);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1) << "temporary removed";
}

TEST(AtomicSave, ProcessKilledBeforeRenameLeavesOldFileIntact) {
    TempDir dir;
    const std::string target = (dir.path() / "m.json").string();
    ASSERT_TRUE(test::succeeded(savePresetFile(sample(2), target)));
    const std::string before = relevo::test::readBytes(target);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        AtomicWriteHooks die;
        die.beforeRename = [] { ::_exit(9); };  // the process vanishes with the new file written but not renamed
        (void)savePresetFile(sample(3), target, die);
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 9);
    EXPECT_EQ(relevo::test::readBytes(target), before);
}

TEST(AtomicSave, UnwritableFolderReportsAndChangesNothing) {
    const Status saved = savePresetFile(sample(2), "/nonexistent/folder/m.json");
    ASSERT_TRUE(test::failedWith(saved, ErrorCode::FileIo));
    EXPECT_NE(saved.error().message.find("/nonexistent/folder/m.json"), std::string::npos);
}

TEST(AtomicSave, KeepsPermissionsOfTheReplacedFile) {
    TempDir dir;
    const std::string target = (dir.path() / "m.json").string();
    ASSERT_TRUE(test::succeeded(savePresetFile(sample(2), target)));
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_TRUE(test::succeeded(savePresetFile(sample(3), target)));
    EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}


// Inline values are parameters named as their inputs: a generic one may be one number, only values
// that differ from the defaults are written, and they read back exactly.
TEST(Preset, InlineValuesRoundTripAndOnlySetOnesAreWritten) {
    const std::string text = R"({"format": "relevo-material", "version": 1,
        "nodes": [{"id": 1, "type": "noise"}, {"id": 2, "type": "multiply", "params": {"b": 0.04}},
                  {"id": 3, "type": "mix", "params": {"a": [1, 2, 3]}},
                  {"id": 4, "type": "output", "params": {"base_color": [0.7, 0.3, 0.2]}}],
        "links": [{"from": {"node": 1, "pin": "out"}, "to": {"node": 2, "pin": "a"}},
                  {"from": {"node": 2, "pin": "out"}, "to": {"node": 4, "pin": "displacement"}}]})";
    PresetLoad load = parsePreset(text, "inline.json");
    ASSERT_TRUE(load.preset) << (load.diagnostics.empty() ? "" : formatDiagnostic(load.diagnostics[0]));
    const Graph& g = load.preset->graph;
    EXPECT_EQ(g.param(*g.findNode(2), "b").number, (std::array<double, 3>{0.04, 0.04, 0.04}));
    EXPECT_EQ(g.param(*g.findNode(3), "a").number, (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(g.param(*g.findNode(4), "base_color").number, (std::array<double, 3>{0.7, 0.3, 0.2}));
    const std::string written = serializePreset(*load.preset);
    EXPECT_NE(written.find("\"b\": 0.04"), std::string::npos) << written;
    EXPECT_EQ(written.find("\"t\""), std::string::npos) << "mix's t was never set: " << written;
    PresetLoad again = parsePreset(written, "memory");
    ASSERT_TRUE(again.preset);
    EXPECT_EQ(*again.preset, *load.preset);
    // The colour's range is the colour's: the loader refuses 2.0 at the component's pointer.
    std::string bad = text;
    bad.replace(bad.find("0.7, 0.3"), 3, "2.0");
    PresetLoad refused = parsePreset(bad, "inline.json");
    EXPECT_FALSE(refused.preset);
    ASSERT_FALSE(refused.diagnostics.empty());
    EXPECT_EQ(refused.diagnostics[0].pointer, "/nodes/3/params/base_color/0");
}

TEST(Preset, TheMeshSettingRoundTripsAndOnlyMeshPathsAreTaken) {
    Preset p;
    p.graph = thesisLumpy();
    EXPECT_EQ(serializePreset(p).find("\"mesh\""), std::string::npos);  // no mesh: not written
    p.graph.settings.mesh = "meshes/rock.glb";
    const std::string text = serializePreset(p);
    PresetLoad load = parsePreset(text, "m.json");
    ASSERT_TRUE(load.preset.has_value());
    EXPECT_EQ(load.preset->graph.settings.mesh, "meshes/rock.glb");
    EXPECT_EQ(serializePreset(*load.preset), text);
    for (const std::string bad : {"5", "\"rock.png\"", "\"\"", "\"a\\nb.obj\"", "\"meshes.obj/x\""}) {
        std::string broken = text;
        broken.replace(broken.find("\"meshes/rock.glb\""), 17, bad);
        PresetLoad refused = parsePreset(broken, "m.json");
        EXPECT_FALSE(refused.preset.has_value()) << bad;
        ASSERT_FALSE(refused.diagnostics.empty()) << bad;
        EXPECT_EQ(refused.diagnostics.back().pointer, "/settings/mesh") << bad;
    }
}

}  // namespace
}  // namespace relevo

namespace relevo {
namespace {

// #17 item 4, collapse: the editor state keeps the collapsed nodes; ids of no node are warnings, dropped.
TEST(PresetEditorState, CollapsedNodesRoundTripAndBadEntriesAreDropped) {
    Preset preset;
    preset.graph.addNode("noise");
    const NodeId out = preset.graph.addNode("output");
    preset.graph.links.push_back({{1, "out"}, {out, "displacement"}});
    ASSERT_TRUE(makeSetCollapsed({1}, true)->apply(preset).ok());
    const std::string text = serializePreset(preset);
    const PresetLoad loaded = parsePreset(text, "c.json");
    ASSERT_TRUE(loaded.preset) << text;
    EXPECT_EQ(loaded.preset->editor.collapsed, std::set<NodeId>{1});
    std::string bad = text;
    const std::size_t at = bad.find("\"collapsed\": [");
    ASSERT_NE(at, std::string::npos) << text;
    bad.insert(at + 14, "77, \"x\", ");
    const PresetLoad warned = parsePreset(bad, "c.json");
    ASSERT_TRUE(warned.preset) << "editor state is cosmetic: a warning, not an error";
    EXPECT_EQ(warned.preset->editor.collapsed, std::set<NodeId>{1});
    int warnings = 0;
    for (const Diagnostic& d : warned.diagnostics) warnings += d.severity == Severity::Warning && d.pointer.rfind("/editor/collapsed/", 0) == 0;
    EXPECT_EQ(warnings, 2);
    // Frames: kept in order; a malformed one is a warning and dropped.
    CanvasFrame frame;
    frame.title = "Relief";
    frame.rect = {-10, -20, 300, 200};
    frame.color = {0.2, 0.5, 0.3};
    preset.editor.frames = {frame};
    const std::string framed = serializePreset(preset);
    const PresetLoad withFrame = parsePreset(framed, "c.json");
    ASSERT_TRUE(withFrame.preset);
    EXPECT_EQ(withFrame.preset->editor.frames, preset.editor.frames);
    std::string badFrame = framed;
    badFrame.replace(badFrame.find("-10.0"), 5, "400.0");  // x0 > x1
    const PresetLoad dropped = parsePreset(badFrame, "c.json");
    ASSERT_TRUE(dropped.preset) << badFrame;
    EXPECT_TRUE(dropped.preset->editor.frames.empty());
    EXPECT_TRUE(std::any_of(dropped.diagnostics.begin(), dropped.diagnostics.end(),
                            [](const Diagnostic& d) { return d.pointer == "/editor/frames/0" && d.severity == Severity::Warning; }));
    // Past the limit: 256 kept, one warning for the rest.
    preset.editor.frames.assign(300, frame);
    const PresetLoad many = parsePreset(serializePreset(preset), "c.json");
    ASSERT_TRUE(many.preset);
    EXPECT_EQ(many.preset->editor.frames.size(), limits::kEditorFrames);
    EXPECT_TRUE(std::any_of(many.diagnostics.begin(), many.diagnostics.end(),
                            [](const Diagnostic& d) { return d.pointer == "/editor/frames" && d.code == ErrorCode::Limit; }));
    preset.editor.frames.clear();
    // A removed node's entry stays for undo but is not saved.
    preset.graph.nodes.erase(preset.graph.nodes.begin());
    EXPECT_EQ(serializePreset(preset).find("\"collapsed\""), std::string::npos);
}

}  // namespace
}  // namespace relevo
