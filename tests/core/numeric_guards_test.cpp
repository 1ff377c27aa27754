// Numeric guards (core/numeric_guards.h, issue #18 item 5): remap spans float32 cannot hold and
// divisions by a constant zero give validation warnings naming the node and parameter; and Perlin
// noise is free of undefined behaviour for every double, huge and non-finite ones included.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/noise_bounds.h"
#include "core/numeric_guards.h"
#include "core/perlin.h"
#include "core/validate.h"
#include "test_support.h"

namespace relevo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Diagnostics warningsOf(const ValidatedGraph& v) {
    Diagnostics out;
    for (const Diagnostic& d : v.diagnostics)
        if (d.severity == Severity::Warning) out.push_back(d);
    return out;
}

// noise → remap → output; nodes[1] is the remap.
Graph remapGraph(double inMin, double inMax, double outMin, double outMax, NodeId& remap) {
    Graph g;
    GraphBuilder b(g);
    const NodeId noise = b.add("noise");
    remap = b.add("remap");
    b.set(remap, "inMin", ParamValue::makeFloat(inMin)).set(remap, "inMax", ParamValue::makeFloat(inMax));
    b.set(remap, "outMin", ParamValue::makeFloat(outMin)).set(remap, "outMax", ParamValue::makeFloat(outMax));
    b.link(noise, "out", remap, "x").link(remap, "out", b.add("output"), "displacement");
    return g;
}

// What the GPU computes for remap, in float32 as the generated GLSL does.
float remapInFloat32(double x, double inMin, double inMax, double outMin, double outMax) {
    const float o0 = static_cast<float>(outMin), o1 = static_cast<float>(outMax);
    return o0 + (static_cast<float>(x) - static_cast<float>(inMin)) * (o1 - o0) / (static_cast<float>(inMax) - static_cast<float>(inMin));
}

TEST(NumericGuards, RemapEndsEqualInFloat32Warn) {
    const double inMin = 0.1, inMax = std::nextafter(0.1, 1.0);  // one double ulp apart
    // The premise: the CPU's remap is finite (about 7e16 · x) where the GPU's is not.
    EXPECT_TRUE(std::isfinite((0.3 - inMin) / (inMax - inMin)));
    EXPECT_FALSE(std::isfinite(remapInFloat32(0.3, inMin, inMax, 0, 1)));
    NodeId remap = 0;
    const ValidatedGraph v = validate(remapGraph(inMin, inMax, 0, 1, remap));
    EXPECT_TRUE(v.ok) << "a warning, not an error";
    const Diagnostics w = warningsOf(v);
    ASSERT_EQ(w.size(), 1u) << (w.empty() ? "" : formatDiagnostic(w[0]));
    EXPECT_EQ(w[0].nodeId, remap);
    EXPECT_EQ(w[0].pointer, "/nodes/1/params/inMax");
    EXPECT_NE(w[0].message.find("remap's inMin 0.1 and inMax 0.10000000000000002 are the same number in float32"), std::string::npos)
        << w[0].message;
    EXPECT_NE(w[0].message.find("the GPU divides by zero"), std::string::npos) << w[0].message;

    // Large ends closer than float32's spacing there (0.0625 at 1e6).
    const ValidatedGraph big = validate(remapGraph(1e6, 999999.99, 0, 1, remap));
    ASSERT_EQ(warningsOf(big).size(), 1u);
    EXPECT_NE(warningsOf(big)[0].message.find("same number in float32"), std::string::npos);
}

TEST(NumericGuards, RemapSubnormalSpanWarns) {
    NodeId remap = 0;
    const ValidatedGraph v = validate(remapGraph(0, 1e-40, 0, 1, remap));  // 1e-40 is subnormal in float32
    ASSERT_TRUE(v.ok);
    const Diagnostics w = warningsOf(v);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].nodeId, remap);
    EXPECT_NE(w[0].message.find("a subnormal that GPUs may flush to 0"), std::string::npos) << w[0].message;
}

TEST(NumericGuards, RemapScaleOverflowingFloat32Warns) {
    NodeId remap = 0;
    // (1e6 − 0) / 1e-33 = 1e39 > 3.4e38: every output the GPU forms from an input ≥ 1 is inf.
    EXPECT_FALSE(std::isfinite(remapInFloat32(1.0, 0, 1e-33, 0, 1e6)));
    const ValidatedGraph v = validate(remapGraph(0, 1e-33, 0, 1e6, remap));
    ASSERT_TRUE(v.ok);
    const Diagnostics w = warningsOf(v);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].pointer, "/nodes/1/params/inMax");
    EXPECT_NE(w[0].message.find("remap's scale (outMax − outMin) / (inMax − inMin) = 1e+39 overflows float32"), std::string::npos)
        << w[0].message;
    // The same span with a narrower output fits (1e33).
    EXPECT_TRUE(warningsOf(validate(remapGraph(0, 1e-33, 0, 1, remap))).empty());
}

TEST(NumericGuards, OrdinaryRemapsGiveNoWarning) {
    NodeId remap = 0;
    const double cases[][4] = {{-1, 1, 0, 1}, {0.1, 0.3, -5, 5}, {1e6 - 1, 1e6, 0, 1}, {1e-30, 2e-30, 0, 1}, {-1e6, 1e6, 1e6, -1e6}};
    for (const auto& c : cases) {
        const ValidatedGraph v = validate(remapGraph(c[0], c[1], c[2], c[3], remap));
        EXPECT_TRUE(v.ok);
        EXPECT_TRUE(warningsOf(v).empty()) << c[0] << " " << c[1] << ": " << formatDiagnostic(warningsOf(v)[0]);
    }
    // inMin = inMax stays validation's error, with no second diagnostic from the guards.
    const ValidatedGraph equal = validate(remapGraph(0.5, 0.5, 0, 1, remap));
    EXPECT_FALSE(equal.ok);
    EXPECT_TRUE(warningsOf(equal).empty());
}

// noise → divide.a; `source` → divide.b; divide → output. Returns the divide's id.
NodeId divideGraph(Graph& g, const std::string& sourceType, ParamValue value, NodeId& source) {
    GraphBuilder b(g);
    const NodeId noise = b.add("noise");
    source = b.add(sourceType);
    if (sourceType != "noise") b.set(source, "value", std::move(value));
    const NodeId divide = b.add("divide");
    b.link(noise, "out", divide, "a").link(source, "out", divide, "b").link(divide, "out", b.add("output"), "displacement");
    return divide;
}

TEST(NumericGuards, DivideByAConstantZeroWarns) {
    for (const double zero : {0.0, -0.0}) {
        Graph g;
        NodeId constant = 0;
        const NodeId divide = divideGraph(g, "constant", ParamValue::makeFloat(zero), constant);
        const ValidatedGraph v = validate(g);
        EXPECT_TRUE(v.ok);
        const Diagnostics w = warningsOf(v);
        ASSERT_EQ(w.size(), 1u);
        EXPECT_EQ(w[0].nodeId, divide);
        EXPECT_EQ(w[0].pointer, "/nodes/2");
        EXPECT_EQ(w[0].message, "divide's input 'b' is linked from constant node " + std::to_string(constant) + " whose 'value' is " +
                                    (std::signbit(zero) ? "-0" : "0") +
                                    ": a division by zero (±inf or NaN on the CPU, undefined in GLSL on the GPU)");
    }
    // A parameter: its current value.
    Graph p;
    NodeId parameter = 0;
    divideGraph(p, "parameter", ParamValue::makeFloat(0), parameter);
    p.findNode(parameter)->params["min"] = ParamValue::makeFloat(-1);
    const Diagnostics pw = warningsOf(validate(p));
    ASSERT_EQ(pw.size(), 1u);
    EXPECT_NE(pw[0].message.find("parameter node " + std::to_string(parameter) + " whose 'value' is currently 0"), std::string::npos)
        << pw[0].message;
    // Zero only once rounded to float32 (and flushed): the GPU divides by 0, the CPU by 1e-50.
    Graph tiny;
    NodeId tinyConstant = 0;
    divideGraph(tiny, "constant", ParamValue::makeFloat(1e-50), tinyConstant);
    const Diagnostics tw = warningsOf(validate(tiny));
    ASSERT_EQ(tw.size(), 1u);
    EXPECT_NE(tw[0].message.find("is 1e-50, which is 0 in float32 on the GPU"), std::string::npos) << tw[0].message;
}

TEST(NumericGuards, DivideByAVectorWithAZeroComponentWarns) {
    Graph g;
    GraphBuilder b(g);
    const NodeId a = b.add("constant_vec3"), zero = b.add("constant_vec3"), divide = b.add("divide");
    b.set(a, "value", ParamValue::makeVec3(1, 1, 1)).set(zero, "value", ParamValue::makeVec3(1, 0, 2));
    b.link(a, "out", divide, "a").link(zero, "out", divide, "b");
    Diagnostics w;
    appendNumericGuardWarnings(g, validate(g).sourceOf, w);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].severity, Severity::Warning);
    EXPECT_EQ(w[0].nodeId, divide);
    EXPECT_NE(w[0].message.find("constant_vec3 node " + std::to_string(zero) + " whose 'value' is (1, 0, 2)"), std::string::npos)
        << w[0].message;
}

// A constant zero reaching b through a muted node (bypassed: validate()) still warns; a muted divide
// (not evaluated) does not.
TEST(NumericGuards, DivideByZeroThroughAMutedNodeWarnsAndAMutedDivideDoesNot) {
    Graph g;
    GraphBuilder b(g);
    const NodeId a = b.constant(1.0), zero = b.constant(0.0), pass = b.add("abs"), divide = b.add("divide"), out = b.add("output");
    b.link(a, "out", divide, "a").link(zero, "out", pass, "x").link(pass, "out", divide, "b").link(divide, "out", out, "displacement");
    EXPECT_TRUE(warningsOf(validate(g)).empty()) << "abs(0) is not a constant source";
    g.findNode(pass)->muted = true;
    const Diagnostics w = warningsOf(validate(g));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].message.find("constant node " + std::to_string(zero)), std::string::npos) << w[0].message;
    g.findNode(divide)->muted = true;
    EXPECT_TRUE(warningsOf(validate(g)).empty());
}

TEST(NumericGuards, DivideByANonZeroOrVaryingInputGivesNoWarning) {
    Graph constant;
    NodeId source = 0;
    divideGraph(constant, "constant", ParamValue::makeFloat(2), source);
    EXPECT_TRUE(warningsOf(validate(constant)).empty());
    Graph varying;  // noise may be 0 somewhere, but it is not a constant: not judged
    divideGraph(varying, "noise", {}, source);
    EXPECT_TRUE(warningsOf(validate(varying)).empty());
}

// Perlin's cell index floor(x) & 255 once converted floor(x) to an integer directly
// (static_cast<long long>(std::floor(x)) & 255, core/perlin.cpp before a919eea): for |x| ≥ 2⁶³, ±inf
// and NaN that conversion is undefined behaviour, and clang's -fsanitize=undefined (its
// float-cast-overflow check, in .ci/sanitize with -fno-sanitize-recover) stops this test at the first
// call with "1e+300 is outside the range of representable values of type 'long long'". The wrap is
// now done in floating point (std::fmod, exact), so every double is defined.
TEST(NumericGuards, PerlinIsDefinedForHugeAndNonFiniteInputs) {
    const double finite[] = {1e300, -1e300, std::ldexp(1.0, 31), -std::ldexp(1.0, 31) - 1, std::ldexp(1.0, 63), -std::ldexp(1.0, 63),
                             1e19, std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
    for (const double v : finite)
        for (int axis = 0; axis < 3; ++axis) {
            double p[3] = {0.3, 0.5, 0.7};
            p[axis] = v;
            const double n = perlinNoise(p[0], p[1], p[2]);
            EXPECT_TRUE(std::isfinite(n)) << v << " on axis " << axis;
            EXPECT_LE(std::abs(n), kPerlinNoiseBound);
            for (double g : perlinNoiseGradient(p[0], p[1], p[2])) EXPECT_TRUE(std::isfinite(g)) << v;
        }
    for (const double v : {kInf, -kInf, kNaN})
        for (int axis = 0; axis < 3; ++axis) {
            double p[3] = {0.3, 0.5, 0.7};
            p[axis] = v;
            EXPECT_TRUE(std::isnan(perlinNoise(p[0], p[1], p[2]))) << v << " on axis " << axis;
            for (double g : perlinNoiseGradient(p[0], p[1], p[2])) EXPECT_TRUE(std::isnan(g)) << v;
        }
}

// The wrap is exact: the noise is 256-periodic bit for bit, across ±2³¹ (where an int conversion
// would overflow) and far beyond, for points whose offset in the cell is representable (< 2⁵¹).
TEST(NumericGuards, PerlinWrapIsExactlyPeriodic) {
    const double reference = perlinNoise(0.25, 0.5, 0.75);
    const auto referenceGradient = perlinNoiseGradient(0.25, 0.5, 0.75);
    for (const double k : {1.0, std::ldexp(1.0, 23), std::ldexp(1.0, 23) + 1, std::ldexp(1.0, 24), std::ldexp(1.0, 35), std::ldexp(1.0, 42)})
        for (const double sign : {1.0, -1.0}) {
            const double x = 0.25 + sign * 256.0 * k;
            ASSERT_EQ(x - std::floor(x), 0.25);
            EXPECT_EQ(perlinNoise(x, 0.5, 0.75), reference) << x;
            EXPECT_EQ(perlinNoise(0.5, x, 0.75), perlinNoise(0.5, 0.25, 0.75)) << x;
            EXPECT_EQ(perlinNoise(0.5, 0.75, x), perlinNoise(0.5, 0.75, 0.25)) << x;
            EXPECT_EQ(perlinNoiseGradient(x, 0.5, 0.75), referenceGradient) << x;
        }
}

// Through the evaluator, as `relevo eval --at` gives points: the noise node at huge and non-finite
// positions (valid parameters reach them too: constants up to 1e6 multiplied in a chain).
TEST(NumericGuards, NoiseNodesEvaluateHugeAndNonFinitePoints) {
    for (const std::string type : {"noise", "fbm", "turbulence", "ridged_multifractal"}) {
        Graph g;
        GraphBuilder b(g);
        b.link(b.add(type), "out", b.add("output"), "displacement");
        const Evaluator e = test::evaluatorFor(g);
        for (const double v : {1e300, -1e300, kInf, -kInf, kNaN}) {
            SurfacePoint p;
            p.position = {v, 0.5, 0.25};
            const double h = e.evaluate(p).displacement;
            if (type == "noise") {
                if (std::isfinite(v)) EXPECT_TRUE(std::isfinite(h)) << type << " at " << v;
                else EXPECT_TRUE(std::isnan(h)) << type << " at " << v;
            }
            const auto jet = e.evaluateJet(p, partialTangents(false));
            (void)jet;
        }
    }
}

}  // namespace
}  // namespace relevo
