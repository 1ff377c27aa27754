// The editor run as a user would, under Xvfb: scripted UI actions through the real canvas, inspector,
// menus and shortcuts; saved presets, undo/redo to identical bytes, screenshots.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "app/image/oiio_image_loader.h"
#include "core/autosave.h"
#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/preset.h"
#include "tests/support/process.h"
#include "tests/support/status.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace relevo;

using CommandRun = relevo::test::CommandResult;

CommandRun relevo(const std::string& args, const std::string& env = "") {
    return relevo::test::runShell((env.empty() ? std::string() : "env " + env + " ") + std::string(RELEVO_BINARY) + " " + args);
}


std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class Editor : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run through with_xvfb.sh";
        dir_ = fs::temp_directory_path() / ("relevo-editor-test-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        // An empty material: only the output node.
        Preset empty;
        empty.description = "empty";
        const NodeId out = empty.graph.addNode("output");
        empty.editor.nodePositions[out] = {760, 300};  // inside the view, so opening keeps the view as saved
        ASSERT_TRUE(relevo::test::succeeded(savePresetFile(empty, path("empty.json"))));
    }
    void TearDown() override {
        if (!HasFailure() && !std::getenv("RELEVO_KEEP_TEST_FILES")) fs::remove_all(dir_);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    CommandRun runScript(const json& script, const std::string& extra = "") {
        std::ofstream(path("script.json")) << script.dump(1);
        return relevo("edit " + path("empty.json") + " --script " + path("script.json") + " " + extra);
    }
    fs::path dir_;
};

json act(const std::string& name, json fields = json::object()) {
    fields["action"] = name;
    return fields;
}
json pin(int node, const std::string& name) { return json::array({node, name}); }

// Pixels in a rectangle that differ from the canvas's background and grid colours.
std::size_t contentPixels(const ImagePixels& img, int x0, int y0, int x1, int y1) {
    std::size_t count = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const float* p = &img.data[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) *
                                       static_cast<std::size_t>(img.channels)];
            const int r = int(std::lround(p[0] * 255)), g = int(std::lround(p[1] * 255)), b = int(std::lround(p[2] * 255));
            const bool background = (std::abs(r - 30) <= 14 && std::abs(g - 31) <= 14 && std::abs(b - 36) <= 14) ||
                                    (std::abs(r - 60) <= 2 && std::abs(g - 62) <= 2 && std::abs(b - 70) <= 2);
            if (!background) ++count;
        }
    return count;
}

ImagePixels loadPng(const std::string& file) {
    OiioImageLoader loader;
    auto image = loader.load(file);
    EXPECT_TRUE(relevo::test::succeeded(image));
    return image ? (*image)->pixels() : ImagePixels{};
}

TEST_F(Editor, BuildsTheThesisMarbleFromAnEmptyGraphThroughTheUiAndUndoesAndRedoesIt) {
    json s = json::array();
    s.push_back(act("save", {{"path", path("empty_before.json")}}));
    // Nodes from the add-node menu (Tab, type, Enter at the cursor); ids follow in order from 2.
    const std::vector<std::pair<std::string, std::array<int, 2>>> adds{
        {"position", {20, 20}},   {"split", {230, 20}},    {"turbulence", {20, 130}}, {"constant", {20, 320}},
        {"add", {230, 200}},      {"constant", {230, 320}}, {"multiply", {430, 260}},  {"add", {430, 60}},
        {"stripes", {630, 60}},   {"constant", {630, 200}}};
    for (const auto& [type, at] : adds) s.push_back(act("add_node", {{"type", type}, {"at", at}}));
    // The last multiply comes from dragging the output's input onto empty canvas.
    s.push_back(act("drag_link_to_empty", {{"to", pin(1, "displacement")}, {"at", {630, 330}}, {"type", "multiply"}}));
    s.push_back(act("expect", {{"nodes", 12}, {"links", 1}, {"link", {pin(12, "out"), pin(1, "displacement")}}}));
    s.push_back(act("set_param", {{"node", 5}, {"param", "value"}, {"value", -0.5}}));
    s.push_back(act("set_param", {{"node", 7}, {"param", "value"}, {"value", 2}}));
    s.push_back(act("set_param", {{"node", 11}, {"param", "value"}, {"value", 0.04}}));
    // A slider drag is one undo step.
    s.push_back(act("begin_drag", {{"node", 10}, {"param", "frequency"}}));
    for (double f : {1.2, 1.4, 1.6}) s.push_back(act("drag", {{"value", f}}));
    s.push_back(act("end_drag"));
    s.push_back(act("expect", {{"history", 15}, {"param", {10, "frequency", 1.6}}}));
    const std::vector<std::pair<json, json>> links{
        {pin(2, "out"), pin(3, "v")},  {pin(5, "out"), pin(6, "a")},  {pin(4, "out"), pin(6, "b")},  {pin(7, "out"), pin(8, "a")},
        {pin(6, "out"), pin(8, "b")},  {pin(3, "x"), pin(9, "a")},    {pin(8, "out"), pin(9, "b")},  {pin(9, "out"), pin(10, "x")},
        {pin(11, "out"), pin(12, "a")}, {pin(10, "out"), pin(12, "b")}};
    for (const auto& [from, to] : links) s.push_back(act("link", {{"from", from}, {"to", to}}));
    // Illegal links are refused with the reason, and leave no step.
    s.push_back(act("link", {{"from", pin(2, "out")}, {"to", pin(10, "x")}, {"expect_refused", true}, {"reason", "type mismatch"}}));
    s.push_back(act("link", {{"from", pin(9, "out")}, {"to", pin(6, "a")}, {"expect_refused", true}, {"reason", "cycle"}}));
    s.push_back(act("move", {{"node", 3}, {"by", {0, 12}}}));
    s.push_back(act("expect", {{"nodes", 12}, {"links", 11}, {"history", 26}, {"dirty", true}}));
    s.push_back(act("save", {{"path", path("marble.json")}}));
    s.push_back(act("expect", {{"dirty", false}}));
    // Undo everything (shortcuts, and once through Edit → Undo), then redo it all.
    for (int i = 0; i < 25; ++i) s.push_back(act("undo"));
    s.push_back(act("menu", {{"path", {"Edit", "Undo"}}}));
    s.push_back(act("expect", {{"nodes", 1}, {"links", 0}, {"can_undo", false}}));
    s.push_back(act("save", {{"path", path("empty_after.json")}}));
    for (int i = 0; i < 24; ++i) s.push_back(act("redo"));
    s.push_back(act("key", {{"keys", "ctrl+y"}}));
    s.push_back(act("menu", {{"path", {"Edit", "Redo"}}}));
    s.push_back(act("expect", {{"can_redo", false}, {"nodes", 12}}));
    s.push_back(act("save", {{"path", path("marble_redo.json")}}));
    s.push_back(act("frame_all"));
    const CommandRun r = runScript(s, "--screenshot " + path("marble.png"));
    ASSERT_EQ(r.exitCode, 0) << r.out;

    EXPECT_EQ(readFile(path("empty_after.json")), readFile(path("empty_before.json")));
    EXPECT_EQ(readFile(path("marble_redo.json")), readFile(path("marble.json")));

    PresetLoad load = loadPresetFile(path("marble.json"));
    ASSERT_TRUE(load.preset);
    Diagnostics diagnostics;
    auto built = Evaluator::create(load.preset->graph, diagnostics);
    ASSERT_TRUE(built) << (diagnostics.empty() ? "" : diagnostics[0].message);
    auto thesis = Evaluator::create(thesisMarble(), diagnostics);
    ASSERT_TRUE(thesis);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-2.0, 2.0);
    for (int i = 0; i < 500; ++i) {
        SurfacePoint p;
        p.position = {coord(rng), coord(rng), coord(rng)};
        EXPECT_NEAR(built->evaluate(p).displacement, thesis->evaluate(p).displacement, 1e-12);
    }

    const ImagePixels shot = loadPng(path("marble.png"));
    ASSERT_EQ(shot.width, 1600);
    ASSERT_EQ(shot.height, 1000);
    // The canvas (left 62%, top 74%) shows the nodes: a good share of it is not background or grid.
    const std::size_t content = contentPixels(shot, 0, 60, 980, 720);
    EXPECT_GT(content, std::size_t(980 * 660 / 8)) << content;
}

// Blender's way: a constant is an inline value on the node, not a Constant node; a colour ramp's stops
// are parameters too. Both are parameter edits (undoable, saved), and the canvas draws the inline
// value widgets and the inspector the ramp's gradient editor without trouble.
TEST_F(Editor, InlineValuesAndRampStopsAreParameterEditsThatSave) {
    json s = json::array();
    s.push_back(act("add_node", {{"type", "noise"}, {"at", {20, 20}}}));        // 2
    s.push_back(act("add_node", {{"type", "multiply"}, {"at", {240, 20}}}));    // 3
    s.push_back(act("add_node", {{"type", "color_ramp"}, {"at", {240, 200}}}));  // 4
    s.push_back(act("link", {{"from", pin(2, "out")}, {"to", pin(3, "a")}}));
    s.push_back(act("link", {{"from", pin(3, "out")}, {"to", pin(1, "displacement")}}));
    s.push_back(act("link", {{"from", pin(2, "out")}, {"to", pin(4, "fac")}}));
    s.push_back(act("link", {{"from", pin(4, "color")}, {"to", pin(1, "base_color")}}));
    s.push_back(act("set_param", {{"node", 3}, {"param", "b"}, {"value", 0.1}}));
    s.push_back(act("set_param", {{"node", 4}, {"param", "stops"}, {"value", 3}}));
    s.push_back(act("set_param", {{"node", 4}, {"param", "color_2"}, {"value", {0.9, 0.2, 0.1}}}));
    s.push_back(act("expect", {{"nodes", 4}, {"links", 4}, {"param", {3, "b", {0.1, 0.1, 0.1}}}}));
    s.push_back(act("select", {{"nodes", {4}}}));
    s.push_back(act("frames", {{"count", 5}}));
    s.push_back(act("save", {{"path", path("inline.json")}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"param", {4, "color_2", {1, 1, 1}}}}));
    const CommandRun r = runScript(s);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    PresetLoad load = loadPresetFile(path("inline.json"));
    ASSERT_TRUE(load.preset);
    const Graph& g = load.preset->graph;
    EXPECT_EQ(g.param(*g.findNode(3), "b").number[0], 0.1);
    EXPECT_EQ(g.param(*g.findNode(4), "stops").asInt(), 3);
    EXPECT_EQ(g.param(*g.findNode(4), "color_2").number, (std::array<double, 3>{0.9, 0.2, 0.1}));
    EXPECT_EQ(g.nodes.size(), 4u);  // no Constant node for the 0.1
}

TEST_F(Editor, CanvasGesturesClipboardSelectionAndMenusGoThroughCommands) {
    json s = json::array();
    s.push_back(act("add_node", {{"type", "noise"}, {"at", {300, 100}}}));
    s.push_back(act("link", {{"from", pin(2, "out")}, {"to", pin(1, "displacement")}}));
    s.push_back(act("detach", {{"input", pin(1, "displacement")}}));
    s.push_back(act("expect", {{"links", 0}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"links", 1}}));
    // A legal link into a connected input replaces the old one.
    s.push_back(act("add_node", {{"type", "fbm"}, {"at", {300, 400}}}));
    s.push_back(act("link", {{"from", pin(3, "out")}, {"to", pin(1, "displacement")}}));
    s.push_back(act("expect", {{"links", 1}, {"link", {pin(3, "out"), pin(1, "displacement")}}}));
    s.push_back(act("click", {{"node", 2}}));
    s.push_back(act("expect", {{"selected", {2}}}));
    s.push_back(act("duplicate"));
    s.push_back(act("expect", {{"nodes", 4}, {"selected", {4}}}));
    s.push_back(act("copy"));
    s.push_back(act("paste", {{"at", {550, 500}}}));
    s.push_back(act("expect", {{"nodes", 5}, {"selected", {5}}}));
    s.push_back(act("delete"));
    s.push_back(act("expect", {{"nodes", 4}, {"selected", json::array()}}));
    s.push_back(act("box_select", {{"from", {250, 380}}, {"to", {520, 420}}}));
    s.push_back(act("expect", {{"selected", {3}}}));
    s.push_back(act("click", {{"node", 2}, {"shift", true}}));
    s.push_back(act("expect", {{"selected", {2, 3}}}));
    s.push_back(act("cut"));
    s.push_back(act("expect", {{"nodes", 2}, {"links", 0}}));
    s.push_back(act("paste", {{"at", {100, 100}}}));
    s.push_back(act("expect", {{"nodes", 4}, {"selected", {5, 6}}}));
    s.push_back(act("select_all"));
    s.push_back(act("expect", {{"selected", {1, 4, 5, 6}}}));
    s.push_back(act("frame_all"));
    s.push_back(act("key", {{"keys", "escape"}}));
    s.push_back(act("expect", {{"selected", json::array()}}));
    s.push_back(act("set_setting", {{"setting", "height_scale"}, {"value", 0.5}}));
    s.push_back(act("set_setting", {{"setting", "surface"}, {"value", "torus"}}));
    s.push_back(act("menu", {{"path", {"Help", "Shortcuts"}}}));
    s.push_back(act("menu", {{"path", {"Edit", "History"}}}));
    s.push_back(act("save", {{"path", path("out.json")}}));
    const CommandRun r = runScript(s, "--screenshot " + path("gestures.png"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    PresetLoad load = loadPresetFile(path("out.json"));
    ASSERT_TRUE(load.preset);
    EXPECT_EQ(load.preset->graph.nodes.size(), 4u);
    EXPECT_EQ(load.preset->graph.settings.heightScale, 0.5);
    EXPECT_EQ(load.preset->graph.settings.surface, SurfaceKind::Torus);
    // The layout lives in XDG_CONFIG_HOME, not in the working directory.
    const char* config = std::getenv("XDG_CONFIG_HOME");
    ASSERT_NE(config, nullptr);
    EXPECT_TRUE(fs::exists(fs::path(config) / "relevo" / "editor-layout.ini"));
    EXPECT_FALSE(fs::exists("imgui.ini"));
}

TEST_F(Editor, BadScriptsNameTheFileAndTheAction) {
    std::ofstream(path("bad.json")) << R"([{"action": "frames", "count": 1}, {"action": "explode"}])";
    CommandRun r = relevo("edit " + path("empty.json") + " --script " + path("bad.json"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("bad.json:/1/action: error: unknown action 'explode'"), std::string::npos) << r.out;

    std::ofstream(path("huge.json")) << R"([{"action": "frames", "count": 1e999}])";  // out of a double's range: not JSON
    r = relevo("edit " + path("empty.json") + " --script " + path("huge.json"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("huge.json: error: not valid JSON"), std::string::npos) << r.out;

    std::ofstream(path("bad2.json")) << R"([{"action": "add_node", "type": "noise"}])";
    r = relevo("edit " + path("empty.json") + " --script " + path("bad2.json"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("bad2.json:/0: error: add_node needs \"at\""), std::string::npos) << r.out;

    // Failing at run time names the action too.
    r = runScript(json::array({act("frames", {{"count", 1}}), act("link", {{"from", pin(7, "out")}, {"to", pin(1, "displacement")}})}));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("script.json:/1: error: link: cannot find output pin 7.out"), std::string::npos) << r.out;
    r = runScript(json::array({act("add_node", {{"type", "no_such_node"}, {"at", {100, 100}}})}));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("/0: error: add_node: the add-node menu did not add"), std::string::npos) << r.out;
    r = runScript(json::array({act("set_param", {{"node", 1}, {"param", "nope"}, {"value", 1}})}));
    EXPECT_EQ(r.exitCode, 1);

    r = relevo("edit " + path("missing.json") + " --screenshot " + path("x.png"));
    EXPECT_EQ(r.exitCode, 1);
    r = relevo("edit a.json b.json");
    EXPECT_EQ(r.exitCode, 2);
}

TEST_F(Editor, ScreenshotOfAShippedMaterial) {
    const CommandRun r = relevo("edit " + std::string(RELEVO_SOURCE_DIR) + "/materials/marble.json --screenshot " + path("shot.png") +
                                " --frames 2");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const ImagePixels shot = loadPng(path("shot.png"));
    ASSERT_EQ(shot.width, 1600);
    EXPECT_GT(contentPixels(shot, 0, 60, 980, 720), std::size_t(980 * 660 / 10));
    // The preview (right, lower half) shows the lit sphere: bright pixels.
    std::size_t bright = 0;
    for (int y = 560; y < 960; ++y)
        for (int x = 1050; x < 1550; ++x)
            if (shot.data[(static_cast<std::size_t>(y) * 1600 + static_cast<std::size_t>(x)) * static_cast<std::size_t>(shot.channels)] > 0.6f) ++bright;
    EXPECT_GT(bright, 20000u);
}

// [SECTION] Part 2: preview, files, export, recovery, node previews

// relevo with environment variables set for this run only.
CommandRun relevoEnv(const std::string& env, const std::string& args) { return relevo(args, env); }

bool samePixels(const ImagePixels& a, const ImagePixels& b) { return a.width == b.width && a.height == b.height && a.data == b.data; }

std::size_t brightPixels(const ImagePixels& img, int x0, int y0, int x1, int y1) {
    std::size_t n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (img.data[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) *
                         static_cast<std::size_t>(img.channels)] > 0.5f)
                ++n;
    return n;
}

std::string marblePath() { return std::string(RELEVO_SOURCE_DIR) + "/materials/marble.json"; }

TEST_F(Editor, ParameterEditChangesThePreviewAndABrokenShaderBadgesTheNodeWhileTheOldImageStays) {
    // A copy of shaders/ whose sin snippet does not compile.
    const fs::path shaders = dir_ / "shaders";
    fs::copy(fs::path(RELEVO_SOURCE_DIR) / "shaders", shaders, fs::copy_options::recursive);
    std::ofstream(shaders / "nodes" / "sin.glsl", std::ios::app) << "\nthis is not glsl;\n";
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("a.png")}}));
    s.push_back(act("set_param", {{"node", 10}, {"param", "value"}, {"value", 0.12}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_older", false}, {"no_badge", 10}}));
    s.push_back(act("save_preview", {{"path", path("b.png")}}));
    s.push_back(act("save_preview", {{"path", path("b_pom.png")}, {"viewport", "pom"}}));
    // Structural edit with the broken type: a sin node between stripes and the multiply.
    s.push_back(act("frame_all"));
    s.push_back(act("drag_link_to_empty", {{"from", pin(9, "out")}, {"at", {700, 440}}, {"type", "sin"}}));
    s.push_back(act("link", {{"from", pin(13, "out")}, {"to", pin(11, "b")}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"badge", 13}, {"preview_older", true}, {"nodes", 13}}));
    s.push_back(act("preview", {{"rotate", {20, 5}}}));  // a camera move redraws the last good version
    s.push_back(act("wait_preview"));
    s.push_back(act("preview", {{"rotate", {-20, -5}}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("c.png")}}));
    s.push_back(act("save_preview", {{"path", path("c_pom.png")}, {"viewport", "pom"}}));
    s.push_back(act("screenshot", {{"path", path("broken.png")}}));
    // Undoing the link brings the graph back to a good one: the badge goes.
    s.push_back(act("undo"));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_older", false}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevoEnv("RELEVO_SHADER_DIR=" + shaders.string(), "edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const ImagePixels a = loadPng(path("a.png")), b = loadPng(path("b.png")), c = loadPng(path("c.png"));
    EXPECT_FALSE(samePixels(a, b)) << "the parameter edit did not change the preview";
    EXPECT_TRUE(samePixels(b, c)) << "the broken shader changed the preview";
    EXPECT_TRUE(samePixels(loadPng(path("b_pom.png")), loadPng(path("c_pom.png"))));
}

// #16 item 4: one image cache for the process, keyed by the file's version. An image file changed
// on disk while the editor runs (another program saving it) reaches the preview without any edit.
TEST_F(Editor, AnImageFileChangedOnDiskReachesThePreview) {
    auto flat = [](float v) {
        ImagePixels p{16, 16, 1, {}};
        p.data.assign(256, v);
        return p;
    };
    ASSERT_TRUE(relevo::test::succeeded(writeImage(path("dark.png"), flat(0.0f), 8)));
    ASSERT_TRUE(relevo::test::succeeded(writeImage(path("bright.png"), flat(1.0f), 8)));
    fs::copy_file(path("dark.png"), path("height.png"));
    Preset p;
    Graph& g = p.graph;
    GraphBuilder b(g);
    const NodeId image = b.add("image_height");
    b.set(image, "path", ParamValue::makeString("height.png"));  // relative to the preset
    b.link(image, "out", b.add("output"), "displacement");
    g.settings.heightScale = 0.3;
    ASSERT_TRUE(relevo::test::succeeded(savePresetFile(p, path("image.json"))));
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("before.png")}}));
    s.push_back(act("copy_file", {{"from", path("bright.png")}, {"to", path("height.png")}}));
    s.push_back(act("frames", {{"count", 150}}));  // the panel looks at the files twice a second
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_older", false}}));
    s.push_back(act("save_preview", {{"path", path("after.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + path("image.json") + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_FALSE(samePixels(loadPng(path("before.png")), loadPng(path("after.png")))) << "the changed image did not reach the preview";
}

// #16 item 4: the preset browser's thumbnails render on the render thread as jobs; frames go on
// meanwhile, and the thumbnails arrive.
TEST_F(Editor, PresetBrowserThumbnailsRenderOnTheRenderThread) {
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("preset_browser", {{"open", true}}));
    s.push_back(act("wait_thumbnails", {{"presets", 2}}));
    s.push_back(act("screenshot", {{"path", path("presets.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
}

TEST_F(Editor, AStructuralEditCompilesOnTheRenderThreadWhileFramesGoOn) {
    // A new node type means new programs: generate, compile, link and the driver's first draws
    // take hundreds of milliseconds on llvmpipe. They run on the preview's thread, so the frame loop
    // keeps drawing (the old image) meanwhile instead of freezing for the compile: here about 70
    // frames of 20–45 ms each during a 2 s update. Mesa's shader cache is off so the compile is real.
    // Node previews render on the same thread, after the preview; they are on here.
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_threaded", true}}));
    s.push_back(act("save_preview", {{"path", path("before.png")}}));
    s.push_back(act("frame_all"));
    s.push_back(act("drag_link_to_empty", {{"from", pin(9, "out")}, {"at", {700, 440}}, {"type", "abs"}}));
    s.push_back(act("link", {{"from", pin(13, "out")}, {"to", pin(11, "b")}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"frames_during_last_update", 10}, {"preview_older", false}, {"no_badge", 13}}));
    s.push_back(act("save_preview", {{"path", path("after.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"), "MESA_SHADER_CACHE_DISABLE=true");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_FALSE(samePixels(loadPng(path("before.png")), loadPng(path("after.png")))) << "the structural edit did not reach the preview";
}

// Issue #13 item 3: an edit shows through the graph interpreter first, the generated programs take
// over when drawn, and the two give the same pixels. The compiling thread is held back 4 s per
// request (RELEVO_PREVIEW_COMPILE_DELAY), so once the interpreter's programs exist the order does not
// depend on this machine's speed.
TEST_F(Editor, EditsShowThroughTheInterpreterFirstThenTheCompiledPrograms) {
    json s = json::array();
    // At start the interpreter's own programs compile too, so either path may draw first.
    s.push_back(act("wait_preview", {{"path", "compiled"}}));
    s.push_back(act("expect", {{"preview_path", "compiled"}, {"compiling", false}}));
    s.push_back(act("save_preview", {{"path", path("before.png")}}));
    s.push_back(act("frame_all"));
    s.push_back(act("drag_link_to_empty", {{"from", pin(9, "out")}, {"at", {700, 440}}, {"type", "abs"}}));
    s.push_back(act("link", {{"from", pin(13, "out")}, {"to", pin(11, "b")}}));
    s.push_back(act("wait_preview", {{"path", "interpreted"}}));
    s.push_back(act("expect", {{"preview_path", "interpreted"}, {"compiling", true}, {"no_badge", 13}}));
    s.push_back(act("save_preview", {{"path", path("interpreted.png")}}));
    s.push_back(act("wait_preview", {{"path", "compiled"}}));
    s.push_back(act("save_preview", {{"path", path("compiled.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevoEnv("RELEVO_PREVIEW_COMPILE_DELAY=4", "edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const ImagePixels before = loadPng(path("before.png")), interpreted = loadPng(path("interpreted.png")),
                      compiled = loadPng(path("compiled.png"));
    EXPECT_FALSE(samePixels(before, interpreted)) << "the structural edit did not reach the interpreter's images";
    ASSERT_EQ(interpreted.data.size(), compiled.data.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < compiled.data.size(); ++i) worst = std::max(worst, double(std::abs(interpreted.data[i] - compiled.data[i])));
    EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << "the interpreter and the compiled programs drew different pixels";
}

// Quitting while a compile runs ends at once: the compiling thread sleeps 600 s uninterruptibly
// before its first request, and the editor must not wait for it.
TEST_F(Editor, QuittingDoesNotWaitForACompile) {
    json s = json::array();
    s.push_back(act("wait_preview", {{"path", "interpreted"}}));
    s.push_back(act("expect", {{"compiling", true}}));
    s.push_back(act("save", {{"path", path("saved.json")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const auto start = std::chrono::steady_clock::now();
    const CommandRun r = relevoEnv("RELEVO_PREVIEW_COMPILE_DELAY=600", "edit " + marblePath() + " --script " + path("script.json"));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_LT(seconds, 300.0) << "the editor waited for the compile";
    EXPECT_TRUE(fs::exists(path("saved.json")));
}

// #17 item 2: a node's preview lies inside the node (which grows to hold it), at its texels' size at
// zoom 1 or more, and says what it shows when hovered.
TEST_F(Editor, NodePreviewsLieInsideTheirNodes) {
    json s = json::array();
    s.push_back(act("wait_thumbnails"));
    // #17 item 3: a document opens framed, and the shipped layouts leave room for the previews.
    s.push_back(act("expect", {{"thumbnails_pending", 0}, {"all_nodes_visible", true}, {"no_overlaps", true}}));
    for (int node : {2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}) s.push_back(act("expect", {{"thumbnail_inside", node}}));
    s.push_back(act("screenshot", {{"path", path("marble.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
}

// Arrange (Shift+P): nodes piled on one another are laid out in columns from the output, each
// column stacked with the nodes' real heights; one undo step puts them back.
TEST_F(Editor, ArrangeLaysOutPiledNodesWithoutOverlapsInOneUndoStep) {
    Preset p;
    GraphBuilder b(p.graph);
    const NodeId noise = b.add("noise"), fbm = b.add("fbm"), add = b.add("add"), out = b.add("output");
    b.link(noise, "out", add, "a");
    b.link(fbm, "out", add, "b");
    b.link(add, "out", out, "displacement");
    for (NodeId id : {noise, fbm, add, out}) p.editor.nodePositions[id] = {100.0 + id, 100.0 + id};  // piled up
    ASSERT_TRUE(relevo::test::succeeded(savePresetFile(p, path("piled.json"))));
    json s = json::array();
    s.push_back(act("wait_thumbnails"));
    s.push_back(act("expect", {{"no_overlaps", false}}));
    s.push_back(act("arrange"));
    s.push_back(act("frame_all"));
    s.push_back(act("expect", {{"no_overlaps", true}, {"all_nodes_visible", true}, {"history", 1}, {"dirty", true}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"no_overlaps", false}, {"dirty", false}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + path("piled.json") + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
}

// #17 item 1: each viewport is rendered at the size it is drawn (the panel's share), and the large
// single-viewport layout renders one image twice as wide.
TEST_F(Editor, PreviewViewportsRenderAtThePanelsSize) {
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_width_at_least", 280}}));
    s.push_back(act("preview", {{"msaa", true}}));  // MSAA (#17 item 1): off by default on llvmpipe, which has 4×
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_samples_at_least", 4}}));
    s.push_back(act("save_preview", {{"path", path("side.png")}}));
    s.push_back(act("preview", {{"grid", false}}));  // the ground grid (#17 item 1) off, then on again
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("no_grid.png")}}));
    s.push_back(act("preview", {{"grid", true}}));
    s.push_back(act("preview", {{"layout", "tessellated"}}));
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_width_at_least", 560}}));
    s.push_back(act("save_preview", {{"path", path("single.png")}}));
    s.push_back(act("screenshot", {{"path", path("window.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    // The grid shows around the sphere, never over it: the images differ in the background, and where
    // the sphere covers a pixel (bright without the grid) they agree, silhouette pixels excepted.
    const ImagePixels withGrid = loadPng(path("side.png")), withoutGrid = loadPng(path("no_grid.png"));
    ASSERT_EQ(withGrid.width, withoutGrid.width);
    ASSERT_EQ(withGrid.height, withoutGrid.height);
    int differing = 0, sphere = 0, overSphere = 0;
    for (std::size_t i = 0; i + 3 < withGrid.data.size(); i += 4) {
        const bool differs = std::abs(withGrid.data[i] - withoutGrid.data[i]) > 2.0f / 255;
        const bool onSphere = withoutGrid.data[i] > 0.5f;
        differing += differs;
        sphere += onSphere;
        overSphere += differs && onSphere;
    }
    EXPECT_GT(differing, 500) << "no ground grid";
    EXPECT_GT(sphere, 1000);
    EXPECT_LE(overSphere * 100, sphere) << "the grid is drawn over the sphere";
    const ImagePixels side = loadPng(path("side.png")), single = loadPng(path("single.png"));
    EXPECT_GE(single.width, 2 * side.width - 16);
}

// #17 item 3: a graph larger than the view gets a minimap; a click on it moves the view there.
TEST_F(Editor, ALargeGraphShowsAMinimap) {
    Preset p;
    NodeId prev = p.graph.addNode("noise");
    p.editor.nodePositions[prev] = {0, 0};
    for (int i = 1; i < 60; ++i) {
        const NodeId n = p.graph.addNode("abs");
        p.editor.nodePositions[n] = {230.0 * i, 150.0 * (i % 3)};
        p.graph.links.push_back({{prev, "out"}, {n, "x"}});
        prev = n;
    }
    const NodeId out = p.graph.addNode("output");
    p.editor.nodePositions[out] = {230.0 * 60, 0};
    p.graph.links.push_back({{prev, "out"}, {out, "displacement"}});
    ASSERT_TRUE(relevo::test::succeeded(savePresetFile(p, path("long.json"))));
    json s = json::array();
    s.push_back(act("frames", {{"count", 3}}));
    s.push_back(act("expect", {{"all_nodes_visible", false}, {"minimap", true}}));
    s.push_back(act("select", {{"nodes", {1}}}));
    s.push_back(act("frame_selection"));
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("expect", {{"minimap", true}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + path("long.json") + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    // A small graph has none.
    std::ofstream(path("script.json")) << json::array({act("frames", {{"count", 3}}), act("expect", {{"minimap", false}})}).dump(1);
    const CommandRun small = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(small.exitCode, 0) << small.out;
}

// #17 item 5: View → UI scale, kept for the next session.
TEST_F(Editor, TheUiScaleIsAMenuSettingKeptForTheNextSession) {
    const fs::path config = dir_ / "config";
    fs::create_directories(config);
    const std::string env = "XDG_CONFIG_HOME=" + config.string();
    json s = json::array({act("expect", {{"ui_scale", 1.0}}), act("menu", {{"path", {"View", "UI scale", "150%"}}}),
                          act("expect", {{"ui_scale", 1.5}}), act("screenshot", {{"path", path("large.png")}})});
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevoEnv(env, "edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(fs::exists(config / "relevo" / "editor-settings.json"));
    std::ofstream(path("script.json")) << json::array({act("expect", {{"ui_scale", 1.5}})}).dump(1);
    r = relevoEnv(env, "edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    // A settings file that is not one is ignored, with a line saying so.
    std::ofstream(config / "relevo" / "editor-settings.json") << "{\"ui_scale\": 40}";
    std::ofstream(path("script.json")) << json::array({act("expect", {{"ui_scale", 1.0}})}).dump(1);
    r = relevoEnv(env, "edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
}

TEST_F(Editor, WithoutARenderThreadThePreviewAndNodePreviewsRenderInline) {
    // The fallback for drivers that give no second shared context: same images, drawn in the frame.
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_threaded", false}}));
    s.push_back(act("save_preview", {{"path", path("a.png")}}));
    s.push_back(act("set_param", {{"node", 10}, {"param", "value"}, {"value", 0.12}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("b.png")}}));
    s.push_back(act("wait_thumbnails"));
    s.push_back(act("expect", {{"thumbnail", 7}, {"thumbnails_pending", 0}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevoEnv("RELEVO_PREVIEW_INLINE=1", "edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_FALSE(samePixels(loadPng(path("a.png")), loadPng(path("b.png")))) << "the parameter edit did not change the preview";
}

TEST_F(Editor, MarbleOnTheTorusBesideItsPomVersionSavedReopenedAndExported) {
    // The "done when" path: from the README's command (relevo edit opens marble), the torus, both
    // viewports, save, reopen, export GLSL and baked maps, each equal to what the command line writes.
    json s = json::array();
    s.push_back(act("set_setting", {{"setting", "surface"}, {"value", "torus"}}));
    s.push_back(act("preview", {{"wireframe", false}, {"difference", true}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("difference.png")}, {"viewport", "difference"}}));
    s.push_back(act("preview", {{"difference", false}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("screenshot", {{"path", path("torus.png")}}));
    s.push_back(act("save", {{"path", path("marble.json")}}));
    s.push_back(act("expect", {{"dirty", false}, {"path", path("marble.json")}, {"recent", {path("marble.json")}}}));
    // An edit, then New: the unsaved-changes prompt; cancel keeps the work, discard drops it.
    s.push_back(act("set_param", {{"node", 10}, {"param", "value"}, {"value", 0.3}}));
    s.push_back(act("new"));
    s.push_back(act("expect", {{"prompt", "unsaved"}}));
    s.push_back(act("confirm", {{"choice", "cancel"}}));
    s.push_back(act("expect", {{"nodes", 12}, {"dirty", true}}));
    s.push_back(act("new"));
    s.push_back(act("confirm", {{"choice", "discard"}}));
    s.push_back(act("expect", {{"nodes", 1}, {"dirty", false}}));
    // Reopen through Open Recent.
    s.push_back(act("open_recent", {{"index", 0}}));
    s.push_back(act("expect", {{"nodes", 12}, {"path", path("marble.json")}, {"dirty", false}, {"param", {10, "value", 0.04}}}));
    s.push_back(act("export_glsl", {{"dir", path("glsl-editor")}}));
    s.push_back(act("export_maps", {{"path", path("h-editor.png")}, {"normal", path("n-editor.png")}, {"size", 128}}));
    // A dropped image adds an image node reading it, named relative to the preset (#17 item 3).
    s.push_back(act("drop", {{"paths", {path("h-editor.png")}}}));
    s.push_back(act("expect", {{"nodes", 13}, {"param", {13, "path", "h-editor.png"}}}));
    // A dropped mesh is drawn instead of the surface, named relative to the preset (#14 item 1); the
    // surface menu takes the surface back.
    s.push_back(act("copy_file", {{"from", std::string(RELEVO_SOURCE_DIR) + "/materials/meshes/rock.glb"}, {"to", path("rock.glb")}}));
    s.push_back(act("drop", {{"paths", {path("rock.glb")}}}));
    s.push_back(act("expect", {{"mesh", "rock.glb"}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_mesh", true}}));
    s.push_back(act("screenshot", {{"path", path("mesh.png")}}));
    // Saved with its mesh and exported: the export holds mesh.bin, as relevo export of the saved file does.
    s.push_back(act("save", {{"path", path("marble_rock.json")}}));
    s.push_back(act("export_glsl", {{"dir", path("glsl-editor-mesh")}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"mesh", ""}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_mesh", false}}));
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;

    // Saved and reopened: the shipped marble with the torus.
    PresetLoad saved = loadPresetFile(path("marble.json")), original = loadPresetFile(marblePath());
    ASSERT_TRUE(saved.preset && original.preset);
    Graph want = original.preset->graph;
    want.settings.surface = SurfaceKind::Torus;
    EXPECT_EQ(saved.preset->graph, want);

    // Two lit viewports side by side.
    const ImagePixels shot = loadPng(path("torus.png"));
    ASSERT_EQ(shot.width, 1600);
    EXPECT_GT(brightPixels(shot, 1000, 560, 1290, 820), 3000u);
    EXPECT_GT(brightPixels(shot, 1300, 560, 1600, 820), 3000u);
    const ImagePixels diff = loadPng(path("difference.png"));
    EXPECT_GT(diff.width, 0);

    // Export GLSL == relevo export, byte for byte; baked maps == relevo bake.
    r = relevo("export " + path("marble.json") + " -o " + path("glsl-cli"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(path("glsl-cli"))) {
        ++files;
        EXPECT_EQ(readFile(e.path()), readFile(dir_ / "glsl-editor" / e.path().filename())) << e.path();
    }
    EXPECT_EQ(files, 21u);  // 14 stages (tessellated, POM, bake, mesh), material.glsl, 4 maps, uniforms.json, README.md
    r = relevo("export " + path("marble_rock.json") + " -o " + path("glsl-cli-mesh"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    files = 0;
    for (const auto& e : fs::directory_iterator(path("glsl-cli-mesh"))) {
        ++files;
        EXPECT_EQ(readFile(e.path()), readFile(dir_ / "glsl-editor-mesh" / e.path().filename())) << e.path();
    }
    EXPECT_EQ(files, 22u);  // and mesh.bin
    EXPECT_TRUE(fs::exists(path("glsl-cli-mesh") + "/mesh.bin"));
    r = relevo("bake " + path("marble.json") + " -o " + path("h-cli.png") + " --normal " + path("n-cli.png") + " --size 128");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(readFile(path("h-cli.png")), readFile(path("h-editor.png")));
    EXPECT_EQ(readFile(path("n-cli.png")), readFile(path("n-editor.png")));
}

TEST_F(Editor, MKeyMutesTheSelectionWhichThePreviewBypassesAndThePresetKeeps) {
    // #17 item 4, mute/bypass: marble's add #5 (turbulence + constant) muted passes the turbulence on.
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("unmuted.png")}, {"viewport", "tess"}}));
    s.push_back(act("select", {{"nodes", {5}}}));
    s.push_back(act("key", {{"keys", "m"}}));
    s.push_back(act("expect", {{"muted", {5}}, {"dirty", true}, {"history", 1}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("muted.png")}, {"viewport", "tess"}}));
    s.push_back(act("screenshot", {{"path", path("muted_editor.png")}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"muted", json::array()}}));
    s.push_back(act("redo"));
    s.push_back(act("select", {{"nodes", {5, 8}}}));
    s.push_back(act("key", {{"keys", "m"}}));  // not all muted: mutes both
    s.push_back(act("expect", {{"muted", {5, 8}}}));
    s.push_back(act("key", {{"keys", "m"}}));  // all muted: unmutes both
    s.push_back(act("expect", {{"muted", json::array()}}));
    s.push_back(act("undo"));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"muted", {5}}}));
    s.push_back(act("save", {{"path", path("marble_muted.json")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    PresetLoad saved = loadPresetFile(path("marble_muted.json"));
    ASSERT_TRUE(saved.preset);
    EXPECT_TRUE(saved.preset->graph.findNode(5)->muted);
    EXPECT_FALSE(saved.preset->graph.findNode(8)->muted);
    EXPECT_FALSE(samePixels(loadPng(path("unmuted.png")), loadPng(path("muted.png")))) << "muting add #5 did not change the preview";
    // The preview draws what relevo render draws for the saved, muted preset (the bypass is the graph's, not the editor's).
    r = relevo("render " + path("marble_muted.json") + " --variant tess --size 160x120 -o " + path("cli_muted.png"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    r = relevo("render " + marblePath() + " --variant tess --size 160x120 -o " + path("cli_unmuted.png"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_FALSE(samePixels(loadPng(path("cli_muted.png")), loadPng(path("cli_unmuted.png"))));
}

TEST_F(Editor, AltClickOnALinkBendsItThroughARerouteThatChangesNothing) {
    // #17 item 4, reroute nodes: marble's multiply #11 → output #12 link, Alt+clicked in its middle.
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("before.png")}, {"viewport", "tess"}}));
    s.push_back(act("alt_click_link", {{"from", {11, "out"}}, {"to", {12, "displacement"}}}));
    s.push_back(act("expect", {{"nodes", 13}, {"selected", {13}}, {"history", 1}, {"link", {{11, "out"}, {13, "x"}}},
                               {"no_link", {{11, "out"}, {12, "displacement"}}}}));
    s.push_back(act("expect", {{"link", {{13, "out"}, {12, "displacement"}}}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("rerouted.png")}, {"viewport", "tess"}}));
    s.push_back(act("save", {{"path", path("marble_reroute.json")}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"nodes", 12}, {"link", {{11, "out"}, {12, "displacement"}}}}));
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(samePixels(loadPng(path("before.png")), loadPng(path("rerouted.png")))) << "a reroute changed the picture";
    PresetLoad saved = loadPresetFile(path("marble_reroute.json"));
    ASSERT_TRUE(saved.preset);
    ASSERT_TRUE(saved.preset->graph.findNode(13));
    EXPECT_EQ(saved.preset->graph.findNode(13)->type, "reroute");
}

TEST_F(Editor, CtrlGGroupsNodesIntoABoxThatOpensUngroupsAndIsSavedWhileTheMaterialStaysTheSame) {
    // #17 item 4, node groups: marble's turbulence part (3–7) becomes one box with one output, 7.out.
    const json members = {3, 4, 5, 6, 7};
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("before.png")}}));
    s.push_back(act("select", {{"nodes", members}}));
    s.push_back(act("key", {{"keys", "ctrl+g"}}));
    s.push_back(act("expect", {{"groups", {{{"name", "Group 1"}, {"nodes", members}}}}, {"hidden", members}, {"history", 1}}));
    s.push_back(act("expect", {{"group_pins", {{"index", 0}, {"inputs", json::array()}, {"outputs", {pin(7, "out")}}}}}));
    s.push_back(act("expect", {{"group_box_in_view", 0}, {"opened_group", -1}, {"no_overlaps", true}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("grouped.png")}}));
    // The box's pins are its nodes' pins: a link dragged from its output links 7.out.
    s.push_back(act("link", {{"from", pin(7, "out")}, {"to", pin(11, "b")}}));
    s.push_back(act("undo"));
    s.push_back(act("click_group", {{"index", 0}, {"by", {-40, 60}}}));  // moves all five nodes
    s.push_back(act("expect", {{"selected", members}, {"history", 2}}));
    s.push_back(act("duplicate"));  // a whole group duplicated is a group again
    s.push_back(act("expect", {{"groups", {{{"name", "Group 1"}, {"nodes", members}}, {{"name", "Group 1 copy"}, {"nodes", {13, 14, 15, 16, 17}}}}}}));
    s.push_back(act("expect", {{"group_pins", {{"index", 1}, {"inputs", json::array()}, {"outputs", {pin(17, "out")}}}}}));
    s.push_back(act("undo"));
    s.push_back(act("click_group", {{"index", 0}, {"double", true}}));  // opens it
    s.push_back(act("expect", {{"opened_group", 0}, {"hidden", {1, 2, 8, 9, 10, 11, 12}}, {"all_nodes_visible", true}}));
    // Dragged onto the input side, turbulence's p becomes one of the group's inputs.
    s.push_back(act("expose_on_group", {{"input", pin(3, "p")}}));
    s.push_back(act("expect", {{"group_pins", {{"index", 0}, {"inputs", {pin(3, "p")}}, {"outputs", {pin(7, "out")}}}}}));
    s.push_back(act("add_node", {{"type", "noise"}, {"at", {300, 80}}}));  // made inside: joins the group
    s.push_back(act("expect", {{"groups", {{{"name", "Group 1"}, {"nodes", {3, 4, 5, 6, 7, 13}}}}}}));
    s.push_back(act("key", {{"keys", "tab"}}));
    s.push_back(act("expect", {{"opened_group", -1}, {"selected", {3, 4, 5, 6, 7, 13}}, {"hidden", {3, 4, 5, 6, 7, 13}}}));
    s.push_back(act("link", {{"from", pin(1, "out")}, {"to", pin(3, "p")}}));  // into the box's new input
    s.push_back(act("undo"));
    s.push_back(act("save", {{"path", path("marble_grouped.json")}}));
    s.push_back(act("key", {{"keys", "ctrl+alt+g"}}));
    s.push_back(act("expect", {{"groups", json::array()}, {"hidden", json::array()}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"groups", {{{"name", "Group 1"}, {"nodes", {3, 4, 5, 6, 7, 13}}}}}}));
    s.push_back(act("open", {{"path", path("marble_grouped.json")}}));
    s.push_back(act("expect", {{"groups", {{{"name", "Group 1"}, {"nodes", {3, 4, 5, 6, 7, 13}}}}}, {"dirty", false}, {"opened_group", -1}}));
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(samePixels(loadPng(path("before.png")), loadPng(path("grouped.png")))) << "grouping changed the picture";
    // Exported flattened: the grouped preset's programs are byte for byte those of the same graph ungrouped.
    PresetLoad saved = loadPresetFile(path("marble_grouped.json"));
    ASSERT_TRUE(saved.preset);
    ASSERT_EQ(saved.preset->editor.groups.size(), 1u);
    Preset plain = *saved.preset;
    plain.editor.groups.clear();
    fs::create_directories(path("plain"));  // the same file name: exports name the preset they come from
    ASSERT_TRUE(relevo::test::succeeded(savePresetFile(plain, path("plain/marble_grouped.json"))));
    ASSERT_EQ(relevo("export " + path("marble_grouped.json") + " -o " + path("grouped_export")).exitCode, 0);
    ASSERT_EQ(relevo("export " + path("plain/marble_grouped.json") + " -o " + path("plain_export")).exitCode, 0);
    std::size_t compared = 0;
    for (const auto& e : fs::directory_iterator(path("plain_export"))) {
        const std::string name = e.path().filename().string();
        std::ifstream a(e.path(), std::ios::binary), b(path("grouped_export/" + name), std::ios::binary);
        const std::string ta((std::istreambuf_iterator<char>(a)), {}), tb((std::istreambuf_iterator<char>(b)), {});
        EXPECT_TRUE(!ta.empty() && ta == tb) << name << " differs";
        ++compared;
    }
    EXPECT_GE(compared, 20u);  // programs, material library, maps, uniforms.json, README
}

TEST_F(Editor, HCollapsesTheSelectionToItsTitleBarAndThePresetKeepsIt) {
    // #17 item 4, collapse: marble's turbulence #3 and add #5.
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("select", {{"nodes", {3, 5}}}));
    s.push_back(act("key", {{"keys", "h"}}));
    s.push_back(act("expect", {{"collapsed", {3, 5}}, {"history", 1}, {"no_overlaps", true}, {"all_nodes_visible", true}}));
    s.push_back(act("expect", {{"title_bar_only", 3}}));  // a collapsed node shows its title bar alone
    s.push_back(act("expect", {{"title_bar_only", 5}}));
    s.push_back(act("link", {{"from", {3, "out"}}, {"to", {8, "b"}}}));  // its pins still take links
    s.push_back(act("undo"));
    s.push_back(act("select", {{"nodes", {3}}}));
    s.push_back(act("key", {{"keys", "h"}}));  // all of the selection collapsed: expands it
    s.push_back(act("expect", {{"collapsed", {5}}}));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"collapsed", {3, 5}}}));
    s.push_back(act("save", {{"path", path("marble_collapsed.json")}}));
    s.push_back(act("open", {{"path", path("marble_collapsed.json")}}));
    s.push_back(act("expect", {{"collapsed", {3, 5}}, {"dirty", false}}));
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    PresetLoad saved = loadPresetFile(path("marble_collapsed.json"));
    ASSERT_TRUE(saved.preset);
    EXPECT_EQ(saved.preset->editor.collapsed, (std::set<NodeId>{3, 5}));
}

TEST_F(Editor, CtrlShiftClickPreviewsOneNodeInThePreviewAndAgainTheMaterial) {
    // #17 item 4, "preview this node in 3D": marble's turbulence #3 as the displacement, then back.
    json s = json::array();
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("material.png")}, {"viewport", "tess"}}));
    s.push_back(act("preview_node", {{"node", 3}}));
    s.push_back(act("expect", {{"previewed_node", 3}, {"history", 0}, {"dirty", false}}));  // a view, not an edit
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("turbulence.png")}, {"viewport", "tess"}}));
    s.push_back(act("preview_node", {{"node", 3}}));
    s.push_back(act("expect", {{"previewed_node", 0}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("material_again.png")}, {"viewport", "tess"}}));
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_FALSE(samePixels(loadPng(path("material.png")), loadPng(path("turbulence.png")))) << "the previewed node did not change the preview";
    EXPECT_TRUE(samePixels(loadPng(path("material.png")), loadPng(path("material_again.png"))));
}

TEST_F(Editor, AnExposedParameterStaysInsideItsOwnRange) {
    // #17 item 4: waves' "wave height" (parameter #8, [0, 0.1]) in the Exposed parameters section;
    // edits outside its own range are refused, inside it they are made.
    json s = json::array();
    s.push_back(act("expect", {{"exposed_parameters", {"wave height"}}}));
    s.push_back(act("set_param", {{"node", 8}, {"param", "value"}, {"value", 0.5}, {"refused", "outside its range [0, 0.1]"}}));
    s.push_back(act("set_param", {{"node", 8}, {"param", "value"}, {"value", -0.01}, {"refused", "outside its range"}}));
    s.push_back(act("expect", {{"param", {8, "value", 0.02}}, {"history", 0}}));
    s.push_back(act("set_param", {{"node", 8}, {"param", "value"}, {"value", 0.07}}));
    s.push_back(act("expect", {{"param", {8, "value", 0.07}}, {"history", 1}}));
    s.push_back(act("screenshot", {{"path", path("exposed.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + std::string(RELEVO_SOURCE_DIR) + "/materials/waves.json --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
}

TEST_F(Editor, CtrlJFramesTheSelectionAndDraggingTheFrameMovesItsNodes) {
    // #17 item 4, frames: marble's turbulence #3 and add #5 framed, the frame dragged by its title.
    json s = json::array();
    s.push_back(act("select", {{"nodes", {3, 5}}}));
    s.push_back(act("key", {{"keys", "ctrl+j"}}));
    s.push_back(act("expect", {{"frames", {"Frame"}}, {"history", 1}}));
    s.push_back(act("drag_frame", {{"index", 0}, {"by", {40, 30}}}));
    s.push_back(act("expect", {{"history", 2}}));  // the whole drag is one step
    s.push_back(act("screenshot", {{"path", path("frame.png")}}));
    s.push_back(act("save", {{"path", path("marble_frame.json")}}));
    s.push_back(act("undo"));
    s.push_back(act("undo"));
    s.push_back(act("expect", {{"can_undo", false}}));  // the frame and its move undone
    std::ofstream(path("script.json")) << s.dump(1);
    CommandRun r = relevo("edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    PresetLoad saved = loadPresetFile(path("marble_frame.json")), original = loadPresetFile(marblePath());
    ASSERT_TRUE(saved.preset && original.preset);
    ASSERT_EQ(saved.preset->editor.frames.size(), 1u);
    EXPECT_EQ(saved.preset->editor.frames[0].title, "Frame");
    for (NodeId id : {3, 5}) {  // inside the frame: moved with it
        const auto was = original.preset->editor.nodePositions.at(id), now = saved.preset->editor.nodePositions.at(id);
        EXPECT_NEAR(now[0] - was[0], 40.0, 1.0) << "node " << id;
        EXPECT_NEAR(now[1] - was[1], 30.0, 1.0) << "node " << id;
    }
    EXPECT_EQ(saved.preset->editor.nodePositions.at(12), original.preset->editor.nodePositions.at(12));  // outside: stays
}

TEST_F(Editor, AGpuResetAutosavesTheWorkAndMakesTheContextsAnew) {
    // llvmpipe never resets, so the reset is simulated where the editor reads
    // glGetGraphicsResetStatus; everything after it is the real recovery: the autosave, new windows
    // and contexts, a new preview thread, the viewer state kept. The preview comes back identical.
    const fs::path config = dir_ / "config";
    fs::create_directories(config);
    json s = json::array();
    s.push_back(act("set_param", {{"node", 10}, {"param", "value"}, {"value", 0.2}}));
    s.push_back(act("preview", {{"rotate", {40, 10}}, {"zoom", 1.3}, {"wireframe", true}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("save_preview", {{"path", path("before.png")}}));
    s.push_back(act("expect", {{"recovery_file", false}, {"context_resets", 0}}));
    s.push_back(act("simulate_context_loss"));
    s.push_back(act("frames", {{"count", 2}}));
    s.push_back(act("expect", {{"recovery_file", true}, {"context_resets", 1}, {"dirty", true}, {"param", {10, "value", 0.2}}}));
    s.push_back(act("wait_preview"));
    s.push_back(act("expect", {{"preview_threaded", true}, {"preview_older", false}}));
    s.push_back(act("save_preview", {{"path", path("after.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevoEnv("XDG_CONFIG_HOME=" + config.string(), "edit " + marblePath() + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("the GPU reset the OpenGL context"), std::string::npos) << r.out;
    EXPECT_TRUE(samePixels(loadPng(path("before.png")), loadPng(path("after.png")))) << "the view was not kept across the reset";
}

TEST_F(Editor, WorkIsRecoveredAfterTheProcessIsKilled) {
    const fs::path config = dir_ / "config";
    fs::create_directories(config);
    const fs::path recovery = config / "relevo" / "recovery";
    json s = json::array();
    s.push_back(act("set_param", {{"node", 10}, {"param", "value"}, {"value", 0.25}}));
    s.push_back(act("frames", {{"count", 10000}}));  // runs until killed
    std::ofstream(path("script.json")) << s.dump(1);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::setenv("XDG_CONFIG_HOME", config.c_str(), 1);
        ::setenv("RELEVO_AUTOSAVE_SECONDS", "1", 1);
        const std::string script = path("script.json"), marble = marblePath();
        std::freopen("/dev/null", "w", stdout);
        ::execl(RELEVO_BINARY, RELEVO_BINARY, "edit", marble.c_str(), "--script", script.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    bool written = false;
    for (int i = 0; i < 600 && !written; ++i) {
        std::error_code ec;
        if (fs::is_directory(recovery, ec))
            for (const auto& e : fs::directory_iterator(recovery, ec)) written |= e.path().extension() == ".autosave";
        if (!written) ::usleep(100000);
    }
    ::usleep(200000);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(written) << "no autosave within 60 s";
    EXPECT_TRUE(WIFSIGNALED(status));

    json t = json::array();
    t.push_back(act("expect", {{"prompt", "recovery"}}));
    t.push_back(act("recover", {{"accept", true}}));
    t.push_back(act("expect", {{"param", {10, "value", 0.25}}, {"dirty", true}, {"nodes", 12}, {"prompt", "none"}}));
    t.push_back(act("save", {{"path", path("recovered.json")}}));
    std::ofstream(path("script2.json")) << t.dump(1);
    const CommandRun r = relevoEnv("XDG_CONFIG_HOME=" + config.string(), "edit " + marblePath() + " --script " + path("script2.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    PresetLoad saved = loadPresetFile(path("recovered.json")), original = loadPresetFile(marblePath());
    ASSERT_TRUE(saved.preset && original.preset);
    Graph want = original.preset->graph;
    want.findNode(10)->params["value"] = ParamValue::makeFloat(0.25);
    EXPECT_EQ(saved.preset->graph, want);
    // Saved and exited cleanly: no recovery file is left.
    std::error_code ec;
    std::size_t left = 0;
    for (const auto& e : fs::directory_iterator(recovery, ec)) left += e.path().extension() == ".autosave";
    EXPECT_EQ(left, 0u);
}

// Every regular file under root with its bytes, skipping those skip names: what a run may not change.
std::map<std::string, std::string> regularFiles(const fs::path& root, const std::set<std::string>& skip) {
    std::map<std::string, std::string> out;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec) && !it->is_symlink(ec) && !skip.count(it->path().string())) out[it->path().string()] = readFile(it->path());
    return out;
}

// Autosaved work for the open document, beside planted files: the victim's own recovery, the victim's
// recovery copied to a name of unsaved work, a FIFO among the recovery files and as recent.json. Only
// the open document's is offered; Recover + Save writes that document and no other file changes.
TEST_F(Editor, RecoverAndSaveWriteOnlyTheOpenDocument) {
    const fs::path config = dir_ / "config", recovery = config / "relevo" / "recovery";
    fs::create_directories(recovery);
    fs::copy_file(marblePath(), path("a.json"));
    fs::copy_file(path("empty.json"), path("victim.json"));
    PresetLoad marble = loadPresetFile(marblePath());
    ASSERT_TRUE(marble.preset);
    Preset work = *marble.preset, planted = *marble.preset;
    work.graph.findNode(10)->params["value"] = ParamValue::makeFloat(0.25);
    planted.description = "planted";
    Autosave earlier(recovery.string());
    ASSERT_TRUE(relevo::test::succeeded(earlier.write(work, path("a.json"))));
    ASSERT_TRUE(relevo::test::succeeded(earlier.write(planted, path("victim.json"))));
    fs::copy_file(earlier.recoveryPath(path("victim.json")), recovery / "untitled-00000000000000aa.autosave");
    ASSERT_EQ(::mkfifo((recovery / "zz-00000000000000ff.autosave").c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo((config / "relevo" / "recent.json").c_str(), 0600), 0);
    const std::string ownRecovery = earlier.recoveryPath(path("a.json"));
    const auto before = regularFiles(dir_, {path("a.json"), ownRecovery});

    json s = json::array();
    s.push_back(act("expect", {{"prompt", "recovery"}}));
    s.push_back(act("recover", {{"accept", true}}));
    s.push_back(act("expect", {{"path", path("a.json")}, {"dirty", true}, {"param", {10, "value", 0.25}}, {"prompt", "none"}}));
    s.push_back(act("save"));
    s.push_back(act("expect", {{"dirty", false}, {"path", path("a.json")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const auto started = std::chrono::steady_clock::now();
    // timeout: a FIFO that blocked the start fails the test (exit 124) instead of hanging it.
    const CommandRun r = relevoEnv("XDG_CONFIG_HOME=" + config.string() + " timeout -k 5 60", "edit " + path("a.json") + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(30));
    EXPECT_NE(r.out.find("recent.json: it is a FIFO"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("recovery file ignored"), std::string::npos) << "only the open document's file is a candidate: " << r.out;

    PresetLoad saved = loadPresetFile(path("a.json"));
    ASSERT_TRUE(saved.preset);
    EXPECT_EQ(saved.preset->graph, work.graph);
    std::error_code ec;
    EXPECT_FALSE(fs::exists(ownRecovery, ec)) << "saved work needs no recovery file";
    // Nothing else changed; the only file that may appear is the editor's window layout.
    auto after = regularFiles(dir_, {path("a.json"), path("script.json"), (config / "relevo" / "editor-layout.ini").string()});
    auto expected = before;
    expected.erase(path("script.json"));
    EXPECT_EQ(after, expected);
    EXPECT_TRUE(fs::is_fifo(recovery / "zz-00000000000000ff.autosave", ec) && fs::is_fifo(config / "relevo" / "recent.json", ec));
}

// The open document's recovery file recording another document: ignored with a line naming it, nothing
// offered, the other document untouched. Then a start without a file: a FIFO, a number and deep
// nesting as unsaved work are ignored (no hang, no failure) and good unsaved work is recovered unsaved.
TEST_F(Editor, RefusedRecoveryFilesAreLoggedAndNotOffered) {
    const fs::path config = dir_ / "config", recovery = config / "relevo" / "recovery";
    fs::create_directories(recovery);
    fs::copy_file(marblePath(), path("a.json"));
    fs::copy_file(path("empty.json"), path("victim.json"));
    const std::string victimBytes = readFile(path("victim.json"));
    Autosave earlier(recovery.string());
    ASSERT_TRUE(relevo::test::succeeded(earlier.write(*loadPresetFile(path("empty.json")).preset, path("victim.json"))));
    fs::rename(earlier.recoveryPath(path("victim.json")), earlier.recoveryPath(path("a.json")));
    json s = json::array();
    s.push_back(act("frames", {{"count", 3}}));
    s.push_back(act("expect", {{"prompt", "none"}, {"path", path("a.json")}}));
    s.push_back(act("save"));
    std::ofstream(path("script.json")) << s.dump(1);
    const std::string env = "XDG_CONFIG_HOME=" + config.string() + " timeout -k 5 60";  // a hang fails, exit 124
    CommandRun r = relevoEnv(env, "edit " + path("a.json") + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("recovery file ignored: " + earlier.recoveryPath(path("a.json")) + ": it records the document"), std::string::npos) << r.out;
    EXPECT_EQ(readFile(path("victim.json")), victimBytes);

    // A start without a file (the default material) also reads unsaved work of earlier sessions.
    ASSERT_EQ(::mkfifo((recovery / "untitled-0000000000000001.autosave").c_str(), 0600), 0);
    std::ofstream(recovery / "untitled-0000000000000002.autosave") << "42\n";
    std::ofstream(recovery / "untitled-0000000000000003.autosave") << std::string(100000, '[');
    Preset unsaved = *loadPresetFile(path("empty.json")).preset;
    unsaved.description = "unsaved work";
    unsaved.editor.nodePositions[unsaved.graph.addNode("constant")] = {100, 100};
    ASSERT_TRUE(relevo::test::succeeded(Autosave(recovery.string()).write(unsaved, "")));
    const std::string marbleBytes = readFile(marblePath());
    json t = json::array();
    t.push_back(act("expect", {{"prompt", "recovery"}}));
    t.push_back(act("recover", {{"accept", true}}));
    t.push_back(act("expect", {{"prompt", "none"}, {"path", ""}, {"nodes", 2}, {"dirty", true}}));
    std::ofstream(path("script2.json")) << t.dump(1);
    r = relevoEnv(env, "edit --script " + path("script2.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    for (const char* why : {"0000000000000001.autosave: it is a FIFO", "0000000000000002.autosave: not a recovery file: line 1 is not a JSON object",
                            "0000000000000003.autosave: not a recovery file: no header line"})
        EXPECT_NE(r.out.find(why), std::string::npos) << why << "\n" << r.out;
    EXPECT_EQ(readFile(marblePath()), marbleBytes);
}

TEST_F(Editor, NodePreviewsOfA200NodeGraphStayWithinTheirPerFrameBudget) {
    // A chain: constant → 198 adds (each adding the constant again) → output.
    Preset big;
    big.description = "200 nodes";
    const NodeId out = big.graph.addNode("output");
    big.editor.nodePositions[out] = {200.0 * 21, 0};
    const NodeId constant = big.graph.addNode("constant");
    big.editor.nodePositions[constant] = {0, 0};
    NodeId prev = constant;
    for (int i = 0; i < 198; ++i) {
        const NodeId n = big.graph.addNode("add");
        big.editor.nodePositions[n] = {200.0 * ((i + 1) % 20), 160.0 * ((i + 1) / 20)};
        big.graph.links.push_back({{prev, "out"}, {n, "a"}});
        big.graph.links.push_back({{constant, "out"}, {n, "b"}});
        prev = n;
    }
    big.graph.links.push_back({{prev, "out"}, {out, "displacement"}});
    ASSERT_EQ(big.graph.nodes.size(), 200u);
    ASSERT_TRUE(relevo::test::succeeded(savePresetFile(big, path("big.json"))));
    json s = json::array();
    s.push_back(act("thumbnails", {{"budget", 3}}));
    // Not waiting for all 200 (each probe program is compiled once, ~0.1 s on llvmpipe, on the
    // render thread): the per-frame upload budget is what is checked, and that previews appear
    // while stale ones wait.
    s.push_back(act("wait_thumbnails", {{"node", 5}}));
    s.push_back(act("expect", {{"thumbnail", 2}}));
    s.push_back(act("expect", {{"thumbnail", 5}}));
    // Hidden for 2 s the render thread goes on: its results pile up, and when the previews show
    // again the budget spreads their uploads, 3 per frame.
    s.push_back(act("thumbnails", {{"enabled", false}}));
    s.push_back(act("frames", {{"count", 100}}));
    s.push_back(act("thumbnails", {{"enabled", true}}));
    s.push_back(act("frames", {{"count", 10}}));
    s.push_back(act("expect", {{"max_thumbnail_uploads_per_frame", 3}}));
    s.push_back(act("thumbnails", {{"node", 2}, {"show", false}}));
    s.push_back(act("expect", {{"no_thumbnail", 2}}));
    s.push_back(act("screenshot", {{"path", path("big.png")}}));
    std::ofstream(path("script.json")) << s.dump(1);
    const CommandRun r = relevo("edit " + path("big.json") + " --script " + path("script.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
}

}  // namespace
