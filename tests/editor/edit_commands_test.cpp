// The editor's command model without a window: every command reverts to identical bytes, links are
// checked with reasons, slider drags merge, paste remaps ids.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/autosave.h"
#include "core/edit_commands.h"
#include "core/recent_files.h"
#include "core/graph_builder.h"
#include "core/node_def.h"
#include "core/preset.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

Preset marblePreset() {
    Preset p;
    p.description = "marble";
    p.graph = thesisMarble();
    for (const Node& n : p.graph.nodes) p.editor.nodePositions[n.id] = {n.id * 100.0, n.id * 10.0};
    return p;
}

NodeId idOf(const Graph& g, const std::string& type, int nth = 0) {
    for (const Node& n : g.nodes)
        if (n.type == type && nth-- == 0) return n.id;
    return -1;
}

// Executes, checks the command changed something, undoes to the original bytes and redoes to the edited ones.
void roundTrip(Preset& p, CommandStack& stack, std::unique_ptr<EditCommand> command) {
    const std::string before = serializePreset(p);
    ASSERT_TRUE(test::succeeded(stack.execute(p, std::move(command))));
    const std::string after = serializePreset(p);
    EXPECT_NE(before, after);
    ASSERT_TRUE(stack.undo(p));
    EXPECT_EQ(serializePreset(p), before);
    ASSERT_TRUE(stack.redo(p));
    EXPECT_EQ(serializePreset(p), after);
}

TEST(EditCommands, EveryCommandRevertsToIdenticalBytes) {
    Preset p = marblePreset();
    CommandStack stack;
    const NodeId stripes = idOf(p.graph, "stripes"), split = idOf(p.graph, "split"), add = idOf(p.graph, "add", 1);
    roundTrip(p, stack, makeAddNode("noise", {5, 6}));
    roundTrip(p, stack, makeMoveNodes({{stripes, {1, 2}}, {split, {3, 4}}}));
    roundTrip(p, stack, makeSetParam(stripes, "frequency", ParamValue::makeFloat(3.0)));
    roundTrip(p, stack, makeDisconnect({add, "a"}));
    roundTrip(p, stack, makeConnect({{split, "y"}, {add, "a"}}));
    roundTrip(p, stack, makeRemoveNodes({split, idOf(p.graph, "multiply")}));
    MaterialSettings s = p.graph.settings;
    s.heightScale = 0.5;
    s.surface = SurfaceKind::Torus;
    roundTrip(p, stack, makeSetSettings(s, "height scale"));
    roundTrip(p, stack, makePaste(copyNodes(p, {stripes, add}), {500, 500}));
    EXPECT_EQ(stack.size(), 8u);
    stack.jumpTo(p, 0);
    EXPECT_EQ(serializePreset(p), serializePreset(marblePreset()));
}

TEST(EditCommands, ConnectReplacesTheLinkIntoAnInput) {
    Preset p = marblePreset();
    CommandStack stack;
    const NodeId stripes = idOf(p.graph, "stripes"), split = idOf(p.graph, "split");
    const std::size_t links = p.graph.links.size();
    ASSERT_TRUE(test::succeeded(stack.execute(p, makeConnect({{split, "z"}, {stripes, "x"}}))));
    EXPECT_EQ(p.graph.links.size(), links);
    int into = 0;
    for (const Link& l : p.graph.links) into += l.to == PinRef{stripes, "x"};
    EXPECT_EQ(into, 1);
    EXPECT_FALSE(stack.execute(p, makeConnect({{split, "z"}, {stripes, "x"}})));  // already there
}

TEST(EditCommands, CheckLinkGivesReasons) {
    const Preset p = marblePreset();
    const Graph& g = p.graph;
    const NodeId position = idOf(g, "position"), stripes = idOf(g, "stripes"), split = idOf(g, "split");
    const NodeId centred = idOf(g, "add", 0), x = idOf(g, "add", 1);
    const Status mismatch = linkRefusal(g, {position, "out"}, {stripes, "x"});  // vec3 into float
    ASSERT_TRUE(test::failedWith(mismatch, ErrorCode::TypeMismatch));
    EXPECT_NE(mismatch.error().message.find("split"), std::string::npos) << mismatch.error().message;  // the hint the user reads
    EXPECT_TRUE(test::failedWith(linkRefusal(g, {x, "out"}, {centred, "a"}), ErrorCode::Cycle));
    EXPECT_TRUE(test::failedWith(linkRefusal(g, {stripes, "out"}, {stripes, "x"}), ErrorCode::Cycle));
    EXPECT_TRUE(test::failedWith(linkRefusal(g, {split, "nope"}, {stripes, "x"}), ErrorCode::Link));
    EXPECT_TRUE(test::succeeded(linkRefusal(g, {split, "y"}, {stripes, "x"})));  // replacing an existing link is legal
    // A generic node fed vec3 on one input cannot take a vec2 on the other: the validator's rule.
    Graph h;
    GraphBuilder b(h);
    const NodeId pos = b.add("position"), uv = b.add("uv"), sum = b.add("add");
    b.link(pos, "out", sum, "a");
    EXPECT_TRUE(test::failedWith(linkRefusal(h, {uv, "out"}, {sum, "b"}), ErrorCode::TypeMismatch));
    EXPECT_TRUE(test::succeeded(linkRefusal(h, {pos, "out"}, {sum, "b"})));
}

TEST(EditCommands, RefusedCommandsLeaveNoStep) {
    Preset p = marblePreset();
    CommandStack stack;
    const std::string before = serializePreset(p);
    EXPECT_TRUE(test::failedWith(stack.execute(p, makeConnect({{idOf(p.graph, "position"), "out"}, {idOf(p.graph, "stripes"), "x"}})),
                                 ErrorCode::TypeMismatch));
    const Status negative = stack.execute(p, makeSetParam(idOf(p.graph, "stripes"), "frequency", ParamValue::makeFloat(-1)));
    ASSERT_TRUE(test::failedWith(negative, ErrorCode::ParamRange));
    EXPECT_NE(negative.error().message.find("frequency"), std::string::npos) << negative.error().message;  // names the parameter
    EXPECT_TRUE(test::failedWith(stack.execute(p, makeAddNode("output", {0, 0})), ErrorCode::Output));  // one output per graph
    EXPECT_TRUE(test::failedWith(stack.execute(p, makeAddNode("no_such_type", {0, 0})), ErrorCode::UnknownNodeType));
    EXPECT_TRUE(test::failedWith(stack.execute(p, makeDisconnect({idOf(p.graph, "turbulence"), "p"})), ErrorCode::Edit));
    EXPECT_EQ(stack.size(), 0u);
    EXPECT_EQ(serializePreset(p), before);
}

// Tessellation settings an edit may set are exactly those the loader accepts: an edited and saved
// file always reopens. Values no clamp can fix are refused; out-of-range ones are clamped (a widget's
// edit), which tests/editor/random_edits_test.cpp covers for every setting.
TEST(EditCommands, TessellationSettingsStayInsideTheLoadersLimits) {
    Preset p = marblePreset();
    CommandStack stack;
    const std::string before = serializePreset(p);
    for (std::array<int, 2> grid : {std::array<int, 2>{0, 4}, {4, 0}, {4, -1}}) {
        MaterialSettings s = p.graph.settings;
        s.patches = grid;
        EXPECT_FALSE(stack.execute(p, makeSetSettings(s, "patches"))) << grid[0] << "x" << grid[1];
    }
    for (double pixels : {std::nan(""), HUGE_VAL}) {
        MaterialSettings s = p.graph.settings;
        s.pixelsPerEdge = pixels;
        EXPECT_FALSE(stack.execute(p, makeSetSettings(s, "pixelsPerEdge"))) << pixels;
    }
    EXPECT_EQ(stack.size(), 0u);
    EXPECT_EQ(serializePreset(p), before);
    for (const auto& [pixels, clamped] : {std::pair{0.25, 0.5}, std::pair{300.0, 256.0}}) {
        MaterialSettings s = p.graph.settings;
        s.pixelsPerEdge = pixels;
        ASSERT_TRUE(test::succeeded(stack.execute(p, makeSetSettings(s, "pixelsPerEdge"))));
        EXPECT_EQ(p.graph.settings.pixelsPerEdge, clamped);
    }
    MaterialSettings wide = p.graph.settings;
    wide.patches = {129, 4};
    ASSERT_TRUE(test::succeeded(stack.execute(p, makeSetSettings(wide, "patches"))));
    EXPECT_EQ(p.graph.settings.patches, (std::array<int, 2>{128, 4}));
    stack.jumpTo(p, 0);
    EXPECT_EQ(serializePreset(p), before);
    MaterialSettings s = p.graph.settings;
    s.tessellation = TessMode::Uniform;
    s.patches = {128, 1};
    s.pixelsPerEdge = 0.5;
    ASSERT_TRUE(test::succeeded(stack.execute(p, makeSetSettings(s, "tessellation"))));
    const PresetLoad reopened = parsePreset(serializePreset(p), "edited.json");
    ASSERT_TRUE(reopened.preset);
    EXPECT_EQ(reopened.preset->graph.settings, s);
}

TEST(EditCommands, ASliderDragIsOneStep) {
    Preset p = marblePreset();
    CommandStack stack;
    const NodeId stripes = idOf(p.graph, "stripes");
    const std::string before = serializePreset(p);
    for (double f : {2.0, 2.5, 3.0}) ASSERT_TRUE(stack.execute(p, makeSetParam(stripes, "frequency", ParamValue::makeFloat(f))));
    EXPECT_EQ(stack.size(), 1u);
    EXPECT_EQ(p.graph.param(*p.graph.findNode(stripes), "frequency").number[0], 3.0);
    stack.closeMerge();
    ASSERT_TRUE(stack.execute(p, makeSetParam(stripes, "frequency", ParamValue::makeFloat(4.0))));
    EXPECT_EQ(stack.size(), 2u);
    stack.undo(p);
    EXPECT_EQ(p.graph.param(*p.graph.findNode(stripes), "frequency").number[0], 3.0);
    stack.undo(p);
    EXPECT_EQ(serializePreset(p), before);
    EXPECT_EQ(stack.history()[0], "Set Stripes " + std::to_string(stripes) + ".frequency");
}

TEST(EditCommands, CleanMarkerFollowsSaves) {
    Preset p = marblePreset();
    CommandStack stack;
    EXPECT_TRUE(stack.isClean());
    (void)stack.execute(p, makeAddNode("noise", {0, 0}));
    EXPECT_FALSE(stack.isClean());
    stack.markClean();
    EXPECT_TRUE(stack.isClean());
    stack.undo(p);
    EXPECT_FALSE(stack.isClean());
    stack.redo(p);
    EXPECT_TRUE(stack.isClean());
    stack.undo(p);
    (void)stack.execute(p, makeAddNode("fbm", {0, 0}));  // the saved state is no longer reachable
    EXPECT_FALSE(stack.isClean());
    stack.undo(p);
    EXPECT_FALSE(stack.isClean());
}

TEST(EditCommands, NewEditAfterUndoDropsRedo) {
    Preset p = marblePreset();
    CommandStack stack;
    (void)stack.execute(p, makeAddNode("noise", {0, 0}));
    (void)stack.execute(p, makeAddNode("fbm", {0, 0}));
    stack.undo(p);
    EXPECT_TRUE(stack.canRedo());
    (void)stack.execute(p, makeAddNode("sin", {0, 0}));
    EXPECT_FALSE(stack.canRedo());
    EXPECT_EQ(stack.history(), (std::vector<std::string>{"Add " + findNodeDef("noise")->title, "Add " + findNodeDef("sin")->title}));
}

TEST(EditCommands, PasteRemapsIdsKeepsInnerLinksAndSkipsASecondOutput) {
    Preset p = marblePreset();
    CommandStack stack;
    std::set<NodeId> all;
    for (const Node& n : p.graph.nodes) all.insert(n.id);
    const std::string clip = copyNodes(p, all);
    const std::size_t nodes = p.graph.nodes.size(), links = p.graph.links.size();
    auto paste = makePaste(clip, {1000, 1000});
    EditCommand* raw = paste.get();
    ASSERT_TRUE(test::succeeded(stack.execute(p, std::move(paste))));
    EXPECT_EQ(p.graph.nodes.size(), 2 * nodes - 1);  // not the output
    const auto created = createdNodes(*raw);
    EXPECT_EQ(created.size(), nodes - 1);
    for (NodeId id : created) EXPECT_GT(id, NodeId(nodes));
    // Links among pasted nodes come along (all but the one into the skipped output).
    EXPECT_EQ(p.graph.links.size(), 2 * links - 1);
    // Positions keep their layout, moved so the top-left is at the paste point.
    double minX = 1e9, minY = 1e9;
    for (NodeId id : created) {
        minX = std::min(minX, p.editor.nodePositions.at(id)[0]);
        minY = std::min(minY, p.editor.nodePositions.at(id)[1]);
    }
    EXPECT_EQ(minX, 1000.0);
    EXPECT_EQ(minY, 1000.0);

    // Into another document (between files), with an output there this time.
    Preset empty;
    CommandStack other;
    ASSERT_TRUE(test::succeeded(other.execute(empty, makePaste(clip, {0, 0}))));
    EXPECT_EQ(empty.graph.nodes.size(), nodes);
    EXPECT_EQ(empty.graph.links.size(), links);
    const Status notJson = other.execute(empty, makePaste("not json", {0, 0}));
    EXPECT_TRUE(test::failedWith(notJson, ErrorCode::Syntax));
    EXPECT_NE(notJson.error().message.find("clipboard"), std::string::npos);
}

TEST(EditCommands, AGroupIsOneStepAndFailsWhole) {
    Preset p;
    p.graph.addNode("output");
    CommandStack stack;
    const std::string before = serializePreset(p);
    std::vector<std::unique_ptr<EditCommand>> ok;
    ok.push_back(makeAddNode("noise", {0, 0}));
    ok.push_back(makeConnect({{2, "out"}, {1, "displacement"}}));
    ASSERT_TRUE(test::succeeded(stack.execute(p, makeGroup(std::move(ok), "Add Noise (linked)"))));
    EXPECT_EQ(stack.size(), 1u);
    EXPECT_EQ(p.graph.links.size(), 1u);
    stack.undo(p);
    EXPECT_EQ(serializePreset(p), before);
    std::vector<std::unique_ptr<EditCommand>> bad;
    bad.push_back(makeAddNode("position", {0, 0}));
    bad.push_back(makeConnect({{2, "out"}, {1, "displacement"}}));  // vec3 into the float displacement
    EXPECT_TRUE(test::failedWith(stack.execute(p, makeGroup(std::move(bad), "bad")), ErrorCode::TypeMismatch));  // the failing step's
    EXPECT_EQ(serializePreset(p), before);
}

}  // namespace
}  // namespace relevo

// [SECTION] Recent files and autosave (core/recent_files, core/autosave), no display.

namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    fs::path p = fs::temp_directory_path() / ("relevo-files-test-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

TEST(RecentFiles, NewestFirstWithoutDuplicatesCappedAndPersisted) {
    const fs::path dir = scratch("recent");
    relevo::RecentFiles r((dir / "recent.json").string());
    for (int i = 0; i < 12; ++i) ASSERT_TRUE(relevo::test::succeeded(r.add((dir / ("m" + std::to_string(i) + ".json")).string())));
    ASSERT_TRUE(relevo::test::succeeded(r.add((dir / "m5.json").string())));
    relevo::RecentFiles again((dir / "recent.json").string());
    again.load();
    ASSERT_EQ(again.entries().size(), relevo::RecentFiles::kMaxEntries);
    EXPECT_EQ(again.entries()[0], (dir / "m5.json").string());
    EXPECT_EQ(again.entries()[1], (dir / "m11.json").string());
    EXPECT_EQ(std::count(again.entries().begin(), again.entries().end(), (dir / "m5.json").string()), 1);
    std::ofstream(dir / "recent.json") << "{not json";
    again.load();
    EXPECT_TRUE(again.entries().empty());
    fs::remove_all(dir);
}

TEST(Autosave, WritesFindsAndDiscardsRecoveryFiles) {
    // Each document finds only its own recovery file (tests/core/autosave_test.cpp checks the refusals).
    const fs::path dir = scratch("autosave");
    relevo::Autosave a((dir / "recovery").string()), earlier((dir / "recovery").string());
    relevo::Preset p;
    p.description = "work";
    p.graph.addNode("output");
    ASSERT_TRUE(relevo::test::succeeded(earlier.write(p, "")));
    ASSERT_TRUE(relevo::test::succeeded(a.write(p, (dir / "marble.json").string())));
    EXPECT_NE(a.recoveryPath((dir / "marble.json").string()), a.recoveryPath((dir / "other" / "marble.json").string()));
    auto pending = a.pending("");
    ASSERT_EQ(pending.size(), 1u);
    EXPECT_EQ(pending[0].preset, p);
    EXPECT_TRUE(pending[0].documentPath.empty());
    pending = a.pending((dir / "marble.json").string());
    ASSERT_EQ(pending.size(), 1u);
    EXPECT_EQ(pending[0].preset, p);
    EXPECT_EQ(pending[0].documentPath, relevo::Autosave::canonicalDocument((dir / "marble.json").string()));
    EXPECT_TRUE(earlier.discard(""));
    EXPECT_TRUE(a.pending("").empty());
    EXPECT_TRUE(a.discard((dir / "marble.json").string()));
    EXPECT_TRUE(a.pending((dir / "marble.json").string()).empty());
    fs::remove_all(dir);
}

}  // namespace
