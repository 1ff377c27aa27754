// Muted nodes (#17 item 4, Blender's mute): validate() bypasses them. A muted node's output passes on
// what its first input of the same type receives; with nothing to pass, the consumer reads its own
// default, and a required input then is an error that names the muted node. Presets keep the flag.
#include <gtest/gtest.h>

#include "core/edit_commands.h"
#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/preset.h"
#include "core/validate.h"
#include "test_support.h"

namespace relevo {
namespace {

// noise → add(a, b = 0.5) → multiply(a, b = 2) → output.
struct Chain {
    Graph graph;
    NodeId noise = 0, add = 0, multiply = 0, output = 0;
    Chain() {
        GraphBuilder b(graph);
        noise = b.add("noise");
        add = b.add("add");
        multiply = b.add("multiply");
        output = b.add("output");
        const NodeId half = b.constant(0.5), two = b.constant(2.0);
        b.link(noise, "out", add, "a").link(half, "out", add, "b").link(add, "out", multiply, "a").link(two, "out", multiply, "b");
        b.link(multiply, "out", output, "displacement");
    }
    void mute(NodeId id) { graph.findNode(id)->muted = true; }
};

double displacementAt(const Graph& g, const SurfacePoint& p) { return test::evaluatorFor(g).evaluate(p).displacement; }

TEST(Mute, AMutedNodePassesItsFirstInputOfTheSameTypeOn) {
    Chain c;
    const auto points = test::randomPoints(16, 2.0);
    const Evaluator noise = test::evaluatorFor(c.graph);
    c.mute(c.add);  // (noise) · 2
    for (const SurfacePoint& p : points)
        EXPECT_NEAR(displacementAt(c.graph, p), 2.0 * noise.evaluateNode(p, c.noise)[0].v[0], 1e-12);
    const ValidatedGraph v = validate(c.graph);
    ASSERT_TRUE(v.ok);
    EXPECT_EQ(std::count(v.order.begin(), v.order.end(), c.add), 0) << "a muted node is not evaluated";
    EXPECT_EQ(v.sourceOf.at({c.multiply, "a"}), (PinRef{c.noise, "out"}));
    c.mute(c.multiply);  // a chain of muted nodes: the noise alone
    for (const SurfacePoint& p : points) EXPECT_NEAR(displacementAt(c.graph, p), noise.evaluateNode(p, c.noise)[0].v[0], 1e-12);
}

TEST(Mute, NothingToPassOnLeavesTheConsumerItsDefaultOrAnError) {
    Chain c;
    c.mute(c.noise);  // no input of its output's type linked: add's a reads its inline value (0)
    for (const SurfacePoint& p : test::randomPoints(4, 1.0)) EXPECT_NEAR(displacementAt(c.graph, p), (0.0 + 0.5) * 2.0, 1e-12);
    Chain d;
    GraphBuilder b(d.graph);
    const NodeId position = b.add("position"), length = b.add("length");
    d.graph.links.back().from = {length, "value"};  // output.displacement ← length(position)
    b.link(position, "out", length, "v");
    ASSERT_TRUE(validate(d.graph).ok) << validate(d.graph).diagnostics.front().message;
    d.mute(length);  // its input is a vec3, its output a float: nothing of the output's type to pass
    const ValidatedGraph v = validate(d.graph);
    EXPECT_FALSE(v.ok);
    EXPECT_TRUE(test::hasErrorContaining(v.diagnostics, "muted node " + std::to_string(length))) << v.diagnostics.front().message;
}

TEST(Mute, TheOutputCannotBeMuted) {
    Chain c;
    c.mute(c.output);
    EXPECT_TRUE(test::hasErrorContaining(validate(c.graph).diagnostics, "cannot be muted"));
}

TEST(Mute, APresetKeepsTheFlagAndAnEditTogglesIt) {
    Chain c;
    Preset preset;
    preset.graph = c.graph;
    ASSERT_TRUE(makeSetMuted({c.add, c.multiply}, true)->apply(preset).ok());
    const std::string text = serializePreset(preset);
    EXPECT_NE(text.find("\"muted\": true"), std::string::npos) << text;
    const PresetLoad loaded = parsePreset(text, "chain.json");
    ASSERT_TRUE(loaded.preset) << text;
    EXPECT_TRUE(loaded.preset->graph.findNode(c.add)->muted);
    EXPECT_FALSE(loaded.preset->graph.findNode(c.noise)->muted);
    EXPECT_EQ(loaded.preset->graph, preset.graph);
    CommandStack stack;
    ASSERT_TRUE(stack.execute(preset, makeSetMuted({c.add}, false)).ok());
    EXPECT_FALSE(preset.graph.findNode(c.add)->muted);
    EXPECT_EQ(stack.history().back(), "Unmute node " + std::to_string(c.add));
    stack.undo(preset);
    EXPECT_TRUE(preset.graph.findNode(c.add)->muted);
    // Not a boolean: a located error.
    std::string bad = text;
    bad.replace(bad.find("\"muted\": true"), 13, "\"muted\": 1");
    const PresetLoad refused = parsePreset(bad, "chain.json");
    EXPECT_FALSE(refused.preset);
    ASSERT_FALSE(refused.diagnostics.empty());
    EXPECT_NE(refused.diagnostics.front().pointer.find("/muted"), std::string::npos) << refused.diagnostics.front().pointer;
}

}  // namespace
}  // namespace relevo
