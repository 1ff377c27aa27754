// The noise-basis node types (value noise, simplex, Voronoi, fractal, domain warp): reference values
// that could fail, their bounds, costs and the interpreter families their graphs enable.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "core/graph_builder.h"
#include "core/graph_cost.h"
#include "core/graph_program.h"
#include "core/lattice_hash.h"
#include "core/noise_functions.h"
#include "core/perlin.h"
#include "core/simplex_noise.h"
#include "core/validate.h"
#include "core/value_noise.h"
#include "core/voronoi.h"
#include "test_support.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

int P(int i) { return perlinPermutation()[static_cast<std::size_t>(i & 255)]; }

TEST(ValueNoise, IsTheLatticeValueAtIntegerPointsWithAFlatGradient) {
    for (int x = -3; x <= 3; ++x)
        for (int y = -2; y <= 2; ++y)
            for (int z = 0; z <= 2; ++z) {
                // Perlin's chain, written out: P[P[P[x] + y] + z] / 127.5 − 1.
                const double lattice = P(P(P(x & 255) + (y & 255)) + (z & 255)) / 127.5 - 1.0;
                const NoiseSample s = valueNoise(x, y, z);
                EXPECT_DOUBLE_EQ(s.value, lattice) << x << " " << y << " " << z;
                EXPECT_DOUBLE_EQ(valueNoiseLattice(x, y, z), lattice);
                for (double g : s.gradient) EXPECT_EQ(g, 0.0);  // fade'(0) = 0: C¹ across cells
            }
    EXPECT_DOUBLE_EQ(valueNoise(0, 0, 0).value, P(P(P(0))) / 127.5 - 1.0);
    EXPECT_DOUBLE_EQ(valueNoise(0, 0, 0).value, 36 / 127.5 - 1.0);  // P[0] = 151, P[151] = 17, P[17] = 36
}

TEST(ValueNoise, StaysWithinPlusMinusOneAndBlendsQuintically) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-300.0, 300.0);
    double largest = 0.0;
    for (int i = 0; i < 200000; ++i) largest = std::max(largest, std::abs(valueNoise(u(rng), u(rng), u(rng)).value));
    EXPECT_LE(largest, 1.0);
    EXPECT_GT(largest, 0.95);
    // Halfway along an edge the fade is ½: the mean of the two lattice values.
    EXPECT_NEAR(valueNoise(0.5, 0, 0).value, (valueNoiseLattice(0, 0, 0) + valueNoiseLattice(1, 0, 0)) / 2, 1e-15);
    // fade(0.25) = 0.103515625
    const double a = valueNoiseLattice(2, 5, 7), b = valueNoiseLattice(3, 5, 7);
    EXPECT_NEAR(valueNoise(2.25, 5, 7).value, a + 0.103515625 * (b - a), 1e-15);
}

TEST(Simplex, StaysWithinItsProvenBoundAndIsScaledToAboutOne) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-300.0, 300.0);
    double max3 = 0.0, max2 = 0.0;
    for (int i = 0; i < 300000; ++i) {
        const double x = u(rng), y = u(rng), z = u(rng);
        max3 = std::max(max3, std::abs(simplexNoise3(x, y, z).value));
        max2 = std::max(max2, std::abs(simplexNoise2(x, y).value));
    }
    EXPECT_LE(max3, kSimplex3Bound);
    EXPECT_LE(max2, kSimplex2Bound);
    EXPECT_GT(max3, 0.85);
    EXPECT_LT(max3, 1.05);
    EXPECT_GT(max2, 0.85);
    EXPECT_LT(max2, 1.05);
    // At a lattice vertex (i, j, k) − (i + j + k)/6 the own corner's kernel is 0 (d = 0) and the other
    // vertices are at |d|² ≥ ¾: noise 0.
    EXPECT_EQ(simplexNoise3(0, 0, 0).value, 0.0);
    EXPECT_EQ(simplexNoise2(0, 0).value, 0.0);
    EXPECT_EQ(simplexNoise3(4 - 2.5, 5 - 2.5, 6 - 2.5).value, 0.0);
}

TEST(Simplex, GradientAtALatticePointIsTheScaledCornerGradient) {
    // Only the own corner reaches a lattice point (the others are at |d|² ≥ ½): ∇ = S · t⁴ g, t = ½.
    const int h = lattice::hash3(4, 5, 6);
    const NoiseSample s = simplexNoise3(4 - 2.5, 5 - 2.5, 6 - 2.5);  // the vertex (4, 5, 6) unskewed
    const int k = h & 15;
    std::array<double, 3> g{0, 0, 0};
    g[k < 8 ? 0 : 1] += (k & 1) ? -1 : 1;
    g[k < 4 ? 1 : (k == 12 || k == 14) ? 0 : 2] += (k & 2) ? -1 : 1;
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(s.gradient[i], kSimplex3Scale * 0.0625 * g[i], 1e-12);
}

// The feature point of cell (x, y, z), as core/voronoi.h documents it.
std::array<double, 3> featurePoint(int x, int y, int z, double jitter) {
    const int h = lattice::hash3(x & 255, y & 255, z & 255);
    const std::uint32_t m = lattice::mix32(static_cast<std::uint32_t>(h));
    return {x + jitter * (m & 1023u) / 1023.0, y + jitter * ((m >> 10) & 1023u) / 1023.0, z + jitter * ((m >> 20) & 1023u) / 1023.0};
}

TEST(Voronoi, F1IsZeroAtAFeaturePointWhereCellIdAndColourAreTheCellsHash) {
    for (const auto& [x, y, z] : std::vector<std::array<int, 3>>{{2, 3, 4}, {-5, 0, 9}, {17, -2, -8}}) {
        const auto q = featurePoint(x, y, z, 0.8);
        const VoronoiSample f1 = voronoi3(q[0], q[1], q[2], 0.8, VoronoiFeature::F1, VoronoiMetric::Euclidean);
        EXPECT_NEAR(f1.distance, 0.0, 1e-12);
        const int h = lattice::hash3(x & 255, y & 255, z & 255);
        EXPECT_DOUBLE_EQ(voronoi3(q[0], q[1], q[2], 0.8, VoronoiFeature::CellId, VoronoiMetric::Euclidean).distance, h / 256.0);
        const std::uint32_t colour = lattice::mix32(static_cast<std::uint32_t>(h) + 256u);
        EXPECT_DOUBLE_EQ(f1.color[0], (colour & 255u) / 255.0);
        EXPECT_DOUBLE_EQ(f1.color[2], ((colour >> 16) & 255u) / 255.0);
    }
}

TEST(Voronoi, WithoutJitterThePointsAreTheLatticeAndTheDistancesKnown) {
    const double x = 0.3, y = 0.1, z = 0.2;
    auto at = [&](VoronoiFeature f, VoronoiMetric m) { return voronoi3(x, y, z, 0.0, f, m).distance; };
    EXPECT_NEAR(at(VoronoiFeature::F1, VoronoiMetric::Euclidean), std::sqrt(0.09 + 0.01 + 0.04), 1e-15);
    EXPECT_NEAR(at(VoronoiFeature::F1, VoronoiMetric::Manhattan), 0.6, 1e-15);
    EXPECT_NEAR(at(VoronoiFeature::F1, VoronoiMetric::Chebyshev), 0.3, 1e-15);
    // F2: the corner (1, 0, 0) in Euclidean (0.49 + 0.01 + 0.04) and Chebyshev (0.7 vs (0, 0, 1)'s 0.8).
    EXPECT_NEAR(at(VoronoiFeature::F2, VoronoiMetric::Euclidean), std::sqrt(0.54), 1e-15);
    EXPECT_NEAR(at(VoronoiFeature::F2, VoronoiMetric::Chebyshev), 0.7, 1e-15);
    EXPECT_NEAR(at(VoronoiFeature::F2MinusF1, VoronoiMetric::Euclidean), std::sqrt(0.54) - std::sqrt(0.14), 1e-15);
    // The nearest bisector of (0, 0, 0) is the plane x = ½.
    EXPECT_NEAR(at(VoronoiFeature::DistanceToEdge, VoronoiMetric::Euclidean), 0.2, 1e-15);
    EXPECT_NEAR(at(VoronoiFeature::DistanceToEdge, VoronoiMetric::Chebyshev), 0.2, 1e-15);  // always Euclidean
    const VoronoiSample edge = voronoi3(x, y, z, 0.0, VoronoiFeature::DistanceToEdge, VoronoiMetric::Euclidean);
    EXPECT_NEAR(edge.gradient[0], -1.0, 1e-15);  // moving towards the plane shrinks it
    EXPECT_NEAR(voronoi2(0.3, 0.9, 0.0, VoronoiFeature::DistanceToEdge, VoronoiMetric::Euclidean).distance, 0.2, 1e-15);
    EXPECT_NEAR(voronoi2(0.3, 0.9, 0.0, VoronoiFeature::F1, VoronoiMetric::Euclidean).distance, std::hypot(0.3, 0.1), 1e-15);
}

TEST(Voronoi, FeaturesAreOrderedAndWithinTheirBounds) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-60.0, 60.0), j(0.0, 1.0);
    for (int i = 0; i < 20000; ++i) {
        const double x = u(rng), y = u(rng), z = u(rng), jitter = j(rng);
        for (int dims : {2, 3}) {
            auto at = [&](VoronoiFeature f, VoronoiMetric m) {
                return dims == 3 ? voronoi3(x, y, z, jitter, f, m).distance : voronoi2(x, y, jitter, f, m).distance;
            };
            for (VoronoiMetric m : {VoronoiMetric::Euclidean, VoronoiMetric::Manhattan, VoronoiMetric::Chebyshev}) {
                const double f1 = at(VoronoiFeature::F1, m), f2 = at(VoronoiFeature::F2, m);
                EXPECT_LE(0.0, f1);
                EXPECT_LE(f1, f2);
                EXPECT_LE(f1, voronoiUpperBound(dims, VoronoiFeature::F1, m));
                EXPECT_LE(f2, voronoiUpperBound(dims, VoronoiFeature::F2, m));
                const double edge = at(VoronoiFeature::DistanceToEdge, m);
                EXPECT_GE(edge, -1e-12);
                EXPECT_LE(edge, voronoiUpperBound(dims, VoronoiFeature::DistanceToEdge, m));
                const double id = at(VoronoiFeature::CellId, m);
                EXPECT_GE(id, 0.0);
                EXPECT_LT(id, 1.0);
            }
            // Chebyshev ≤ Euclidean ≤ Manhattan point by point, so for the nearest too.
            EXPECT_LE(at(VoronoiFeature::F1, VoronoiMetric::Chebyshev), at(VoronoiFeature::F1, VoronoiMetric::Euclidean) + 1e-15);
            EXPECT_LE(at(VoronoiFeature::F1, VoronoiMetric::Euclidean), at(VoronoiFeature::F1, VoronoiMetric::Manhattan) + 1e-15);
        }
    }
}

// [SECTION] The nodes
struct OneNode {
    Graph graph;
    NodeId node = 0;
};
OneNode oneNode(const std::string& type, const std::vector<std::pair<std::string, ParamValue>>& params) {
    OneNode t;
    GraphBuilder b(t.graph);
    t.node = b.add(type);
    for (const auto& [name, value] : params) b.set(t.node, name, value);
    const NodeDef& def = *findNodeDef(type);
    NodeId use = t.node;
    if (def.outputs[0].type == PinType::Vec3) {
        use = b.add("split");
        b.link(t.node, def.outputs[0].name, use, "v");
    }
    b.link(use, def.outputs[0].type == PinType::Vec3 ? "x" : def.outputs[0].name, b.add("output"), "displacement");
    return t;
}

TEST(NoiseBasisNodes, FractalOfOneOctaveIsItsBasisAndOctavesSum) {
    SurfacePoint p;
    p.position = {0.37, -1.21, 2.05};
    auto value = [&](const std::string& basis, int octaves) {
        OneNode t = oneNode("fractal", {{"basis", ParamValue::makeEnum(basis == "simplex" ? 0 : basis == "value" ? 1 : 2)},
                                        {"octaves", ParamValue::makeInt(octaves)},
                                        {"frequency", ParamValue::makeFloat(1.5)},
                                        {"amplitude", ParamValue::makeFloat(0.8)}});
        return test::evaluatorFor(t.graph).evaluateNode(p, t.node)[0][0];
    };
    const auto& q = p.position;
    EXPECT_DOUBLE_EQ(value("value", 1), 0.8 * valueNoise(q[0] * 1.5, q[1] * 1.5, q[2] * 1.5).value);
    EXPECT_DOUBLE_EQ(value("simplex", 1), 0.8 * simplexNoise3(q[0] * 1.5, q[1] * 1.5, q[2] * 1.5).value);
    EXPECT_DOUBLE_EQ(value("voronoi_f1", 1),
                     0.8 * voronoi3(q[0] * 1.5, q[1] * 1.5, q[2] * 1.5, 1.0, VoronoiFeature::F1, VoronoiMetric::Euclidean).distance);
    // Two octaves: the second at frequency · 2 and amplitude · ½.
    EXPECT_DOUBLE_EQ(value("value", 2), 0.8 * valueNoise(q[0] * 1.5, q[1] * 1.5, q[2] * 1.5).value +
                                            0.4 * valueNoise(q[0] * 3.0, q[1] * 3.0, q[2] * 3.0).value);
}

TEST(NoiseBasisNodes, DomainWarpIsPerlinFbmAtOffsetPoints) {
    SurfacePoint p;
    p.position = {0.4, 0.7, -0.2};
    OneNode t = oneNode("domain_warp", {{"strength", ParamValue::makeFloat(0.0)}});
    EXPECT_EQ(test::evaluatorFor(t.graph).evaluateNode(p, t.node)[0][0], 0.4);  // strength 0: the identity
    OneNode w = oneNode("domain_warp", {{"strength", ParamValue::makeFloat(0.3)}, {"octaves", ParamValue::makeInt(3)}});
    const Value out = test::evaluatorFor(w.graph).evaluateNode(p, w.node)[0];
    const FractalParams f{1.0, 1.0, 3, 2.0, 0.5};
    EXPECT_DOUBLE_EQ(out[0], 0.4 + 0.3 * fbm({0.4, 0.7, -0.2}, f));
    EXPECT_DOUBLE_EQ(out[1], 0.7 + 0.3 * fbm({0.4 + 5.2, 0.7 + 1.3, -0.2 + 2.8}, f));
    EXPECT_DOUBLE_EQ(out[2], -0.2 + 0.3 * fbm({0.4 + 1.7, 0.7 + 9.2, -0.2 + 4.4}, f));
}

TEST(NoiseBasisNodes, CostsCountCellsAndOctaves) {
    auto cost = [](const std::string& type, const std::vector<std::pair<std::string, ParamValue>>& params) {
        OneNode t = oneNode(type, params);
        const ValidatedGraph v = validate(t.graph);
        EXPECT_TRUE(v.ok) << type;
        return graphCost(t.graph, v).noiseEvaluations;
    };
    EXPECT_EQ(cost("voronoi", {}), 8);
    EXPECT_EQ(cost("voronoi_2d", {}), 3);
    EXPECT_EQ(cost("value_noise", {}), 1);
    EXPECT_EQ(cost("simplex_2d", {}), 1);
    EXPECT_EQ(cost("fractal", {{"octaves", ParamValue::makeInt(8)}}), 8);
    EXPECT_EQ(cost("fractal", {{"octaves", ParamValue::makeInt(8)}, {"basis", ParamValue::makeEnum(2)}}), 64);
    EXPECT_EQ(cost("domain_warp", {{"octaves", ParamValue::makeInt(5)}}), 15);
}

TEST(NoiseBasisNodes, ParametersOutsideTheirRangesAreRefused) {
    for (const auto& [type, name, value] : std::vector<std::tuple<std::string, std::string, ParamValue>>{
             {"voronoi", "jitter", ParamValue::makeFloat(1.5)},
             {"voronoi_2d", "jitter", ParamValue::makeFloat(-0.1)},
             {"voronoi", "feature", ParamValue::makeEnum(5)},
             {"fractal", "octaves", ParamValue::makeInt(17)},
             {"fractal", "basis", ParamValue::makeEnum(3)},
             {"domain_warp", "octaves", ParamValue::makeInt(0)}}) {
        OneNode t = oneNode(type, {{name, value}});
        EXPECT_FALSE(validate(t.graph).ok) << type << "." << name;
    }
    EXPECT_TRUE(validate(oneNode("voronoi", {{"jitter", ParamValue::makeFloat(0.0)}}).graph).ok);
}

TEST(NoiseBasisNodes, OnlyGraphsUsingAFamilyEnableItsInterpreterCases) {
    auto material = [](const std::string& type, const std::vector<std::pair<std::string, ParamValue>>& params) {
        OneNode t = oneNode(type, params);
        const ValidatedGraph v = validate(t.graph);
        const Result<GraphProgram> program = lowerGraph(t.graph, v, {});
        EXPECT_TRUE(test::succeeded(program));
        return program ? interpreterMaterial(*program).code : std::string();
    };
    const std::string cellular = "#define RELEVO_INTERP_CELLULAR\n", gradient = "#define RELEVO_INTERP_GRADIENT_NOISE\n";
    // A Perlin-only graph's interpreter material enables no family; these graphs' base colour is the
    // output's own, which the material reads without running the interpreter, and they are float
    // programs (GraphProgram::floatValues).
    const std::string constantColor = "#define RELEVO_INTERP_CONSTANT_BASE_COLOR\n", include = "#pragma relevo include \"interpreter/material.glsl\"\n";
    const std::string floatValues = "#define RELEVO_INTERP_FLOAT_VALUES\n";
    EXPECT_EQ(material("fbm", {}), constantColor + floatValues + include);
    EXPECT_EQ(material("noise", {}), constantColor + floatValues + include);
    const std::string voronoi = material("voronoi", {});
    EXPECT_NE(voronoi.find(cellular), std::string::npos);
    EXPECT_EQ(voronoi.find(gradient), std::string::npos);
    EXPECT_EQ(voronoi.find(cellular), 0u);  // before the include
    EXPECT_NE(material("simplex_2d", {}).find(gradient), std::string::npos);
    EXPECT_EQ(material("simplex_2d", {}).find(cellular), std::string::npos);
    // In the assembled interpreter program the families' code is behind #ifdefs that only a
    // family's #define (from the material, before the interpreter's text) opens.
    auto program = [](const std::string& materialCode) {
        MaterialGlsl m;
        m.code = materialCode;
        const auto source = assembleProgram(ProgramKind::Eval, m, ProgramVariant{});
        EXPECT_TRUE(test::succeeded(source));
        return source ? source->stages.compute : std::string();
    };
    const std::string perlinProgram = program(material("fbm", {})), voronoiProgram = program(voronoi);
    EXPECT_EQ(perlinProgram.find(cellular), std::string::npos);
    EXPECT_EQ(perlinProgram.find(gradient), std::string::npos);
    EXPECT_NE(perlinProgram.find("#ifdef RELEVO_INTERP_CELLULAR"), std::string::npos);
    ASSERT_NE(voronoiProgram.find(cellular), std::string::npos);
    EXPECT_LT(voronoiProgram.find(cellular), voronoiProgram.find("#ifdef RELEVO_INTERP_CELLULAR"));
    EXPECT_EQ(voronoiProgram.find(gradient), std::string::npos);
    // A fractal's family follows its basis.
    EXPECT_NE(material("fractal", {}).find(gradient), std::string::npos);
    const std::string cellularFractal = material("fractal", {{"basis", ParamValue::makeEnum(2)}});
    EXPECT_NE(cellularFractal.find(cellular), std::string::npos);
    EXPECT_EQ(cellularFractal.find(gradient), std::string::npos);
    // The ALU families: the core arithmetic needs none; shaping, vectors and images each their own.
    EXPECT_EQ(material("multiply", {}), constantColor + include);
    EXPECT_EQ(material("stripes", {}), constantColor + include);
    EXPECT_EQ(material("pow", {}), "#define RELEVO_INTERP_SHAPING\n" + constantColor + include);
    EXPECT_EQ(material("vector_rotate", {}), "#define RELEVO_INTERP_VECTORS\n" + constantColor + include);
    EXPECT_EQ(material("mix", {}), "#define RELEVO_INTERP_ARITHMETIC\n" + constantColor + include);
    EXPECT_EQ(material("divide", {}), "#define RELEVO_INTERP_ARITHMETIC\n" + constantColor + include);
    EXPECT_EQ(material("transform", {}).find("#define RELEVO_INTERP_VECTORS\n"), 0u);
    // A base colour linked from a node runs through the interpreter like the displacement.
    {
        Graph g;
        GraphBuilder b(g);
        const NodeId color = b.add("color"), out = b.add("output");
        b.link(b.add("fbm"), "out", out, "displacement");
        b.link(color, "out", out, "base_color");
        const ValidatedGraph v = validate(g);
        const Result<GraphProgram> linked = lowerGraph(g, v, {});
        ASSERT_TRUE(test::succeeded(linked));
        EXPECT_FALSE(linked->constantBaseColor);
        EXPECT_EQ(interpreterMaterial(*linked).code, include);
    }
    // Every interpreter case outside the core sits behind one of the families' #ifdefs.
    for (const char* family : {"RELEVO_INTERP_ARITHMETIC", "RELEVO_INTERP_SHAPING", "RELEVO_INTERP_VECTORS", "RELEVO_INTERP_IMAGES"})
        EXPECT_NE(perlinProgram.find(std::string("#ifdef ") + family), std::string::npos) << family;
}

}  // namespace
}  // namespace relevo
