// "Preview this node in 3D" (#17 item 4): the viewer graph's output reads the chosen node.
#include <gtest/gtest.h>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/viewer_graph.h"
#include "test_support.h"

namespace relevo {
namespace {

TEST(ViewerGraph, AFloatNodeBecomesTheDisplacementAndAVec3OneTheBaseColour) {
    const Graph marble = thesisMarble();
    const Evaluator full = test::evaluatorFor(marble);
    for (const Node& n : marble.nodes) {
        if (n.type == "output" || n.type == "position" || n.type == "split") continue;
        const auto viewed = viewerGraph(marble, n.id);
        ASSERT_TRUE(viewed) << n.type << ": " << viewed.error().message;
        const Evaluator e = test::evaluatorFor(*viewed);
        for (const SurfacePoint& p : test::randomPoints(8, 1.0))
            EXPECT_DOUBLE_EQ(e.evaluate(p).displacement, full.evaluateNode(p, n.id)[0].v[0]) << n.type << " #" << n.id;
    }
    // A vec3 (position): the base colour shows it, the displacement stays the material's.
    NodeId position = 0;
    for (const Node& n : marble.nodes)
        if (n.type == "position") position = n.id;
    const auto viewed = viewerGraph(marble, position);
    ASSERT_TRUE(viewed) << viewed.error().message;
    const Evaluator e = test::evaluatorFor(*viewed);
    for (const SurfacePoint& p : test::randomPoints(8, 1.0)) {
        EXPECT_EQ(e.evaluate(p).baseColor, p.position);
        EXPECT_DOUBLE_EQ(e.evaluate(p).displacement, full.evaluate(p).displacement);
    }
}

TEST(ViewerGraph, WhatCannotBePreviewedIsSaid) {
    const Graph marble = thesisMarble();
    NodeId output = 0;
    for (const Node& n : marble.nodes)
        if (n.type == "output") output = n.id;
    EXPECT_FALSE(viewerGraph(marble, output));
    EXPECT_FALSE(viewerGraph(marble, 999));
    Graph invalid = marble;
    invalid.links.clear();
    const auto refused = viewerGraph(invalid, 1);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("not valid"), std::string::npos);
    Graph uv;
    GraphBuilder b(uv);
    const NodeId u = b.add("uv"), out = b.add("output"), c = b.constant(0.1);
    b.link(c, "out", out, "displacement");
    const auto vec2 = viewerGraph(uv, u);
    ASSERT_FALSE(vec2);
    EXPECT_NE(vec2.error().message.find("vec2"), std::string::npos);
}

}  // namespace
}  // namespace relevo
