// Graph cost (core/graph_cost.h, issue #18 item 2): what one sample evaluates, counted over the nodes
// the output depends on, and validation's refusal above core/limits.h's kNodesPerSample and
// kNoiseEvaluationsPerSample.
#include <gtest/gtest.h>

#include "core/graph_builder.h"
#include "core/graph_cost.h"
#include "core/limits.h"
#include "core/validate.h"

namespace relevo {
namespace {

// count nodes of `type` (with `octaves` when > 0) summed by a chain of adds into the output:
// 2 · count nodes in all.
Graph summed(const std::string& type, int count, int octaves = 0) {
    Graph g;
    GraphBuilder b(g);
    NodeId sum = -1;
    for (int i = 0; i < count; ++i) {
        const NodeId n = b.add(type);
        if (octaves > 0) b.set(n, "octaves", ParamValue::makeInt(octaves));
        if (sum < 0) {
            sum = n;
            continue;
        }
        const NodeId add = b.add("add");
        b.link(sum, "out", add, "a").link(n, "out", add, "b");
        sum = add;
    }
    b.link(sum, "out", b.add("output"), "displacement");
    return g;
}

const Diagnostic* costError(const ValidatedGraph& v) {
    for (const Diagnostic& d : v.diagnostics)
        if (d.severity == Severity::Error && d.message.find("too costly") != std::string::npos) return &d;
    return nullptr;
}

TEST(GraphCost, CountsEachFractalOctaveAndEachNodeTheOutputDependsOn) {
    const Graph g = summed("fbm", 3, 7);
    const ValidatedGraph v = validate(g);
    ASSERT_TRUE(v.ok);
    const GraphCost cost = graphCost(g, v);
    EXPECT_EQ(cost.nodes, 6);  // 3 fbm, 2 add, the output
    EXPECT_EQ(cost.noiseEvaluations, 21);
}

TEST(GraphCost, PlainNoiseCountsOnceAndMathNodesNotAtAll) {
    const Graph g = summed("noise", 4);
    const ValidatedGraph v = validate(g);
    ASSERT_TRUE(v.ok);
    EXPECT_EQ(graphCost(g, v).noiseEvaluations, 4);
    const Graph stripes = summed("constant", 5);
    const ValidatedGraph s = validate(stripes);
    ASSERT_TRUE(s.ok);
    EXPECT_EQ(graphCost(stripes, s).noiseEvaluations, 0);
    EXPECT_EQ(graphCost(stripes, s).nodes, 10);
}

TEST(GraphCost, NodesTheOutputDoesNotReadAndSharedInputsCountOnce) {
    Graph g;
    GraphBuilder b(g);
    const NodeId fbm = b.add("fbm");
    b.set(fbm, "octaves", ParamValue::makeInt(5));
    const NodeId add = b.add("add");
    b.link(fbm, "out", add, "a").link(fbm, "out", add, "b").link(add, "out", b.add("output"), "displacement");
    const NodeId unused = b.add("ridged_multifractal");
    b.set(unused, "octaves", ParamValue::makeInt(16));
    const ValidatedGraph v = validate(g);
    ASSERT_TRUE(v.ok);
    const GraphCost cost = graphCost(g, v);
    EXPECT_EQ(cost.nodes, 3);
    EXPECT_EQ(cost.noiseEvaluations, 5);  // the fbm once, though two inputs read it; the ridged not at all
}

TEST(GraphCost, ValidationRefusesNoiseEvaluationsAboveTheLimit) {
    const int perNode = 16, atLimit = limits::kNoiseEvaluationsPerSample / perNode;
    const ValidatedGraph ok = validate(summed("fbm", atLimit, perNode));
    EXPECT_TRUE(ok.ok);
    EXPECT_EQ(costError(ok), nullptr);
    const ValidatedGraph over = validate(summed("fbm", atLimit + 1, perNode));
    EXPECT_FALSE(over.ok);
    EXPECT_TRUE(over.order.empty());
    const Diagnostic* e = costError(over);
    ASSERT_NE(e, nullptr);
    EXPECT_NE(e->message.find(std::to_string((atLimit + 1) * perNode) + " noise evaluations per sample"), std::string::npos) << e->message;
    EXPECT_NE(e->message.find("limit " + std::to_string(limits::kNoiseEvaluationsPerSample)), std::string::npos);
    EXPECT_EQ(e->pointer, "/nodes");
}

TEST(GraphCost, ValidationRefusesMoreNodesThanTheLimit) {
    const int atLimit = limits::kNodesPerSample / 2;  // summed() makes 2 · count nodes
    EXPECT_TRUE(validate(summed("constant", atLimit)).ok);
    const ValidatedGraph over = validate(summed("constant", atLimit + 1));
    EXPECT_FALSE(over.ok);
    const Diagnostic* e = costError(over);
    ASSERT_NE(e, nullptr);
    EXPECT_NE(e->message.find("depends on " + std::to_string(2 * atLimit + 2) + " nodes"), std::string::npos) << e->message;
}

}  // namespace
}  // namespace relevo
