// Colour ramp and float curve: reference values, their derivatives, and the rules on their stops.
#include <gtest/gtest.h>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/ramp_curve.h"
#include "core/validate.h"

namespace relevo {
namespace {

const std::vector<RampStop> kStops = {{0.2, {0, 0, 0}}, {0.6, {1, 0.5, 0}}, {0.6, {0, 0, 1}}, {1.0, {1, 1, 1}}};

TEST(ColorRamp, LinearConstantAndEaseBetweenStops) {
    EXPECT_EQ(rampColor(kStops, RampInterpolation::Linear, 0.0), (Rgb{0, 0, 0}));  // before the first stop
    EXPECT_EQ(rampColor(kStops, RampInterpolation::Linear, 1.5), (Rgb{1, 1, 1}));  // after the last
    Rgb slope;
    const Rgb mid = rampColor(kStops, RampInterpolation::Linear, 0.4, &slope);
    EXPECT_NEAR(mid[0], 0.5, 1e-15);
    EXPECT_NEAR(mid[1], 0.25, 1e-15);
    EXPECT_NEAR(slope[0], 2.5, 1e-12);  // (1 − 0) / (0.6 − 0.2)
    EXPECT_EQ(rampColor(kStops, RampInterpolation::Constant, 0.5, &slope), (Rgb{0, 0, 0}));
    EXPECT_EQ(slope, (Rgb{0, 0, 0}));
    // Two stops at 0.6: the jump, and from 0.6 on the right-hand stop's segment.
    EXPECT_EQ(rampColor(kStops, RampInterpolation::Constant, 0.6), (Rgb{0, 0, 1}));
    // Ease: smoothstep weights, 0.5 at the middle with slope 1.5 / span.
    const Rgb ease = rampColor(kStops, RampInterpolation::Ease, 0.3, &slope);
    EXPECT_NEAR(ease[0], 0.15625, 1e-15);  // f = 0.25: f²(3 − 2f)
    EXPECT_NEAR(slope[0], 6 * 0.25 * 0.75 / 0.4, 1e-12);
}

TEST(FloatCurve, PassesThroughItsPointsAndNeverOvershoots) {
    const std::vector<CurvePoint> p = {{0, 0}, {0.3, 0.8}, {0.5, 0.8}, {1, 1}};
    for (const CurvePoint& q : p) EXPECT_NEAR(curveValue(p, q.x), q.y, 1e-15);
    EXPECT_EQ(curveValue(p, -3.0), 0.0);
    EXPECT_EQ(curveValue(p, 7.0), 1.0);
    double slope = 1.0;
    curveValue(p, 0.4, &slope);
    EXPECT_EQ(slope, 0.0);  // the flat segment between equal y stays flat (a monotone cubic)
    for (double x = 0.0; x <= 1.0; x += 0.001) {
        const double y = curveValue(p, x, &slope);
        EXPECT_GE(y, -1e-12) << x;
        EXPECT_LE(y, 1.0 + 1e-12) << x;
        EXPECT_LE(std::abs(slope), curveSlopeBound(p) + 1e-9) << x;
        const double h = 1e-6;
        if (x > h && x < 1 - h && std::abs(x - 0.3) > 2 * h && std::abs(x - 0.5) > 2 * h) {
            EXPECT_NEAR(slope, (curveValue(p, x + h) - curveValue(p, x - h)) / (2 * h), 1e-5) << x;
        }
    }
}

TEST(RampNodes, StopsOutOfOrderAreRefusedAtTheParameters) {
    Graph g;
    GraphBuilder b(g);
    const NodeId ramp = b.add("color_ramp"), curve = b.add("float_curve"), split = b.add("split");
    b.link(ramp, "color", split, "v").link(split, "x", curve, "value").link(curve, "value", b.add("output"), "displacement");
    ASSERT_TRUE(validate(g).ok);
    b.set(ramp, "position_2", ParamValue::makeFloat(0.0)).set(ramp, "position_1", ParamValue::makeFloat(0.5));
    b.set(curve, "point_2", ParamValue::makeVec2(-1.0, 0.0));
    const ValidatedGraph v = validate(g);
    int found = 0;
    for (const Diagnostic& d : v.diagnostics) {
        found += d.message.find("color_ramp's stops must be in order") != std::string::npos && d.nodeId == ramp;
        found += d.message.find("float_curve's points must have increasing x") != std::string::npos && d.nodeId == curve;
    }
    EXPECT_EQ(found, 2);
    // Stops past the count are not in use, and not checked.
    b.set(ramp, "position_1", ParamValue::makeFloat(0.0)).set(ramp, "position_2", ParamValue::makeFloat(1.0));
    b.set(ramp, "position_3", ParamValue::makeFloat(0.0));
    b.set(curve, "point_2", ParamValue::makeVec2(0.5, 0.25));
    EXPECT_TRUE(validate(g).ok);
}

// The node reads its stops from its parameters: a three-stop ramp evaluated on the CPU.
TEST(RampNodes, TheNodeEvaluatesItsStops) {
    Graph g;
    GraphBuilder b(g);
    const NodeId ramp = b.add("color_ramp"), out = b.add("output");
    b.set(ramp, "stops", ParamValue::makeInt(3)).set(ramp, "fac", ParamValue::makeFloat(0.75));
    b.set(ramp, "position_2", ParamValue::makeFloat(0.5)).set(ramp, "color_2", ParamValue::makeColor(1, 0, 0));
    b.set(ramp, "position_3", ParamValue::makeFloat(1.0)).set(ramp, "color_3", ParamValue::makeColor(0, 0, 1));
    b.link(ramp, "color", out, "base_color").link(b.constant(0), "out", out, "displacement");
    Diagnostics d;
    auto e = Evaluator::create(g, d);
    ASSERT_TRUE(e);
    const MaterialSample s = e->evaluate(SurfacePoint{});
    EXPECT_NEAR(s.baseColor[0], 0.5, 1e-15);
    EXPECT_NEAR(s.baseColor[1], 0.0, 1e-15);
    EXPECT_NEAR(s.baseColor[2], 0.5, 1e-15);
}

}  // namespace
}  // namespace relevo
