// Node groups (#17 item 4): editor state over a flat graph. Making a group keeps the pins that links
// cross its edge at; the box shows those and any other crossing; presets keep groups (malformed parts
// dropped with a located warning); deleting nodes takes them out of their group and undo puts them
// back; what is added inside an opened group joins it; the material is the same grouped or not.
#include <gtest/gtest.h>

#include "core/edit_commands.h"
#include "core/glsl_generator.h"
#include "core/node_groups.h"
#include "core/preset.h"
#include "core/validate.h"
#include "test_support.h"

namespace relevo {
namespace {

Preset marble() {
    PresetLoad load = loadPresetFile(test::sourcePath("materials/marble.json"));
    EXPECT_TRUE(load.preset.has_value());
    return *load.preset;
}

// marble: turbulence #3 + constant #4 → add #5, × constant #6 (multiply #7) → add #8 ← split #2.
const std::set<NodeId> kTurbulencePart{3, 4, 5, 6, 7};

TEST(NodeGroups, AGroupKeepsThePinsLinksCrossItsEdgeAt) {
    const Preset p = marble();
    auto g = makeNodeGroup(p, kTurbulencePart, "Veins");
    ASSERT_TRUE(g) << g.error().message;
    EXPECT_EQ(g->name, "Veins");
    EXPECT_TRUE(g->inputs.empty());
    EXPECT_EQ(g->outputs, (std::vector<PinRef>{{7, "out"}}));
    auto h = makeNodeGroup(p, {8, 9}, "Stripes");
    ASSERT_TRUE(h);
    EXPECT_EQ(h->inputs, (std::vector<PinRef>{{8, "a"}, {8, "b"}}));
    EXPECT_EQ(h->outputs, (std::vector<PinRef>{{9, "out"}}));
}

TEST(NodeGroups, KeptPinsStayWhenTheirLinkGoesAndNewCrossingsAppear) {
    Preset p = marble();
    NodeGroup g = *makeNodeGroup(p, {8, 9}, "Stripes");
    std::erase_if(p.graph.links, [](const Link& l) { return l.to == PinRef{8, "a"}; });  // split.x no longer feeds it
    EXPECT_EQ(groupPins(p.graph, g).inputs, (std::vector<PinRef>{{8, "a"}, {8, "b"}})) << "a kept pin stays on the box";
    p.graph.links.push_back({{1, "out"}, {9, "x"}});  // not kept, but now crossing: shown too
    std::erase_if(p.graph.links, [](const Link& l) { return l.to == PinRef{9, "x"} && l.from.node == 8; });
    EXPECT_EQ(groupPins(p.graph, g).inputs, (std::vector<PinRef>{{8, "a"}, {8, "b"}, {9, "x"}}));
}

TEST(NodeGroups, MakingAGroupRefusesWhatCannotBeGrouped) {
    Preset p = marble();
    EXPECT_FALSE(makeNodeGroup(p, {}, "G"));
    EXPECT_FALSE(makeNodeGroup(p, {3, 99}, "G"));
    p.editor.groups.push_back(*makeNodeGroup(p, {3, 4}, "First"));
    auto twice = makeNodeGroup(p, {4, 5}, "Second");
    ASSERT_FALSE(twice);
    EXPECT_NE(twice.error().message.find("node 4 is already in the group 'First'"), std::string::npos) << twice.error().message;
}

TEST(NodeGroups, GroupsProblemNamesWhatIsWrong) {
    const Preset p = marble();
    NodeGroup a = *makeNodeGroup(p, {3, 4}, "A");
    EXPECT_EQ(groupsProblem(p.graph, {a}), std::nullopt);
    NodeGroup b = a;
    b.name = "B";
    EXPECT_NE(groupsProblem(p.graph, {a, b}).value_or("").find("node 3 is in two groups"), std::string::npos);
    NodeGroup c = a;
    c.inputs.push_back({9, "x"});  // not a member's pin
    EXPECT_NE(groupsProblem(p.graph, {c}).value_or("").find("9.x"), std::string::npos);
    c = a;
    c.outputs.push_back({3, "nope"});
    EXPECT_TRUE(groupsProblem(p.graph, {c}));
    c = a;
    c.nodes.insert(1234);
    EXPECT_NE(groupsProblem(p.graph, {c}).value_or("").find("1234"), std::string::npos);
}

TEST(NodeGroups, PresetsKeepGroupsAndTheMaterialIsTheSameGroupedOrNot) {
    Preset p = marble();
    const std::string before = serializePreset(p);
    p.editor.groups.push_back(*makeNodeGroup(p, kTurbulencePart, "Veins"));
    p.editor.groups.push_back(*makeNodeGroup(p, {8, 9}, "Stripes"));
    const std::string text = serializePreset(p);
    EXPECT_NE(text.find("\"groups\""), std::string::npos);
    PresetLoad back = parsePreset(text, "grouped.json");
    ASSERT_TRUE(back.preset);
    EXPECT_TRUE(back.diagnostics.empty()) << back.diagnostics.front().message;
    EXPECT_EQ(back.preset->editor.groups, p.editor.groups);
    EXPECT_EQ(serializePreset(*back.preset), text) << "load → save gives the same bytes";
    // Exported flattened: the graph and so the generated code are those of the ungrouped preset.
    EXPECT_EQ(back.preset->graph, parsePreset(before, "plain.json").preset->graph);
    const Graph& g = back.preset->graph;
    EXPECT_EQ(generateMaterial(g, validate(g)).code, generateMaterial(p.graph, validate(p.graph)).code);
}

TEST(NodeGroups, MalformedGroupsAreDroppedWithALocatedWarning) {
    Preset p = marble();
    std::string text = serializePreset(p);
    const std::string groups = R"("groups": [
      {"name": "Good", "nodes": [3, 4, 77], "inputs": [{"node": 9, "pin": "x"}], "outputs": [{"node": 4, "pin": "out"}]},
      {"name": "Overlap", "nodes": [4, 5]},
      {"nodes": "all"},
      {"name": "", "nodes": [6]}
    ],
    "view")";
    const auto at = text.find("\"view\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 6, groups);
    PresetLoad load = parsePreset(text, "g.json");
    ASSERT_TRUE(load.preset);
    const auto& g = load.preset->editor.groups;
    ASSERT_EQ(g.size(), 2u);
    EXPECT_EQ(g[0].nodes, (std::set<NodeId>{3, 4}));
    EXPECT_TRUE(g[0].inputs.empty()) << "9.x is not a member's input";
    EXPECT_EQ(g[0].outputs, (std::vector<PinRef>{{4, "out"}}));
    EXPECT_EQ(g[1].nodes, (std::set<NodeId>{5})) << "node 4 is in the earlier group";
    std::string pointers;
    for (const Diagnostic& d : load.diagnostics) pointers += d.pointer + " ";
    for (const char* pointer : {"/editor/groups/0/nodes/2", "/editor/groups/0/inputs/0", "/editor/groups/1/nodes/0", "/editor/groups/2", "/editor/groups/3"})
        EXPECT_NE(pointers.find(pointer), std::string::npos) << pointer << " in " << pointers;
}

TEST(NodeGroups, DeletingNodesTakesThemOutOfTheirGroupAndUndoPutsThemBack) {
    Preset p = marble();
    CommandStack stack;
    ASSERT_TRUE(stack.execute(p, makeSetNodeGroups({*makeNodeGroup(p, {8, 9}, "Stripes")}, "Group")));
    const std::string grouped = serializePreset(p);
    ASSERT_TRUE(stack.execute(p, makeRemoveNodes({9})));
    ASSERT_EQ(p.editor.groups.size(), 1u);
    EXPECT_EQ(p.editor.groups[0].nodes, (std::set<NodeId>{8}));
    EXPECT_EQ(groupsProblem(p.graph, p.editor.groups), std::nullopt) << "no pin of the deleted node is left";
    ASSERT_TRUE(stack.execute(p, makeRemoveNodes({8})));
    EXPECT_TRUE(p.editor.groups.empty()) << "an emptied group goes";
    ASSERT_TRUE(stack.undo(p));
    ASSERT_TRUE(stack.undo(p));
    EXPECT_EQ(serializePreset(p), grouped);
    ASSERT_TRUE(stack.undo(p));
    EXPECT_TRUE(p.editor.groups.empty());
}

TEST(NodeGroups, WhatIsAddedInsideAnOpenedGroupJoinsIt) {
    Preset p = marble();
    CommandStack stack;
    ASSERT_TRUE(stack.execute(p, makeSetNodeGroups({*makeNodeGroup(p, {8, 9}, "Stripes")}, "Group")));
    auto add = makeIntoNodeGroup(makeAddNode("noise", {10, 10}), 0);
    const EditCommand* raw = add.get();
    ASSERT_TRUE(stack.execute(p, std::move(add)));
    const std::vector<NodeId> created = createdNodes(*raw);
    ASSERT_EQ(created.size(), 1u);
    EXPECT_TRUE(p.editor.groups[0].nodes.count(created[0]));
    ASSERT_TRUE(stack.execute(p, makeIntoNodeGroup(makePaste(copyNodes(p, {3, 4}), {0, 0}), 0)));
    EXPECT_EQ(p.editor.groups[0].nodes.size(), 5u);
    ASSERT_TRUE(stack.undo(p));
    ASSERT_TRUE(stack.undo(p));
    EXPECT_EQ(p.editor.groups[0].nodes, (std::set<NodeId>{8, 9}));
    EXPECT_FALSE(stack.execute(p, makeIntoNodeGroup(makeAddNode("noise", {0, 0}), 5))) << "no group 5";
    // A group duplicated whole: its copies are a new group with the same kind of pins.
    NodeGroup like = p.editor.groups[0];
    like.name = "Stripes copy";
    ASSERT_TRUE(stack.execute(p, makeAsNewNodeGroup(makePaste(copyNodes(p, {8, 9}), {0, 300}), like)));
    ASSERT_EQ(p.editor.groups.size(), 2u);
    EXPECT_EQ(p.editor.groups[1].name, "Stripes copy");
    const std::vector<NodeId> copies(p.editor.groups[1].nodes.begin(), p.editor.groups[1].nodes.end());
    ASSERT_EQ(copies.size(), 2u);
    EXPECT_EQ(p.editor.groups[1].inputs, (std::vector<PinRef>{{copies[0], "a"}, {copies[0], "b"}})) << "the original's kept pins, on the copies";
    EXPECT_EQ(p.editor.groups[1].outputs, (std::vector<PinRef>{{copies[1], "out"}}));
    EXPECT_EQ(groupsProblem(p.graph, p.editor.groups), std::nullopt);
    ASSERT_TRUE(stack.undo(p));
    EXPECT_EQ(p.editor.groups.size(), 1u);
    NodeGroup bad = p.editor.groups[0];
    bad.nodes.insert(4321);
    EXPECT_FALSE(stack.execute(p, makeSetNodeGroups({bad}, "Bad")));
}

}  // namespace
}  // namespace relevo
