// Issue #13 item 1: Perlin batches (core/glsl_generator.cpp). Three or more noise, fBm, turbulence
// and ridged-multifractal nodes ready together run in one loop over lib/fractal.glsl's
// relevo_perlinFractal, their parameters in the u_perlin_* uniform arrays. The batched code must
// compute what the CPU reference does — values and derivatives, for every rule, with one sample
// point shared by the batch and with a point per node, and for a batched node that another function
// (a probe of it alone) calls directly — and a parameter edit must reach its array element.
#include <cmath>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "render_test_support.h"

namespace relevo::render_test {
namespace {

constexpr double kTolerance = 1e-4;
constexpr int kPoints = 24;

int occurrences(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// `count` nodes of the Perlin family (the four types in turn) with random parameters, summed by a
// chain of adds into the displacement; with `warped`, every other node samples a transformed point
// instead of the position, so the batch needs a point per node.
struct PerlinGraph {
    Graph graph;
    std::vector<NodeId> noise, sums;
};
PerlinGraph perlinGraph(int count, bool warped, unsigned seed) {
    static const char* const kTypes[] = {"noise", "fbm", "turbulence", "ridged_multifractal"};
    PerlinGraph t;
    GraphBuilder b(t.graph);
    std::mt19937 rng(seed);
    const NodeId transform = warped ? b.add("transform") : 0;
    if (warped) randomiseParams(t.graph, transform, rng);
    NodeId sum = 0;
    for (int i = 0; i < count; ++i) {
        const NodeId n = b.add(kTypes[i % 4]);
        randomiseParams(t.graph, n, rng);
        if (warped && i % 2) b.link(transform, "out", n, "p");
        t.noise.push_back(n);
        if (i == 0) {
            sum = n;
            continue;
        }
        const NodeId add = b.add("add");
        b.link(sum, "out", add, "a");
        b.link(n, "out", add, "b");
        t.sums.push_back(add);
        sum = add;
    }
    b.link(sum, "out", b.add("output"), "displacement");
    return t;
}

class PerlinBatchTest : public RenderTest {
protected:
    // GPU values and derivatives of every noise node and every partial sum against the CPU.
    void compare(const PerlinGraph& t, const std::string& what) {
        MaterialRenderer renderer(nullptr, {}, maxTessLevel());
        Diagnostics diagnostics;
        ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics)) << what;
        auto cpu = Evaluator::create(t.graph, diagnostics, nullptr, {});
        ASSERT_TRUE(cpu) << what;
        const std::vector<SurfacePoint> points = randomPoints(kPoints, 3.0, 1313);
        const std::array<SurfaceTangent, 2> tangents = {partialTangents(true)[0], partialTangents(true)[2]};
        std::vector<NodeId> probed = t.noise;
        probed.insert(probed.end(), t.sums.begin(), t.sums.end());
        for (NodeId id : probed) {
            // Values through the value functions, then values and derivatives through the jet functions.
            auto values = renderer.evaluate(points, PinRef{id, "out"}, diagnostics);
            ASSERT_TRUE(values) << what << " node " << id;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const double want = cpu->evaluateNode(points[i], id).at(0)[0];
                EXPECT_NEAR((*values)[i][0], want, kTolerance * std::max(1.0, std::abs(want))) << what << " node " << id << " at point " << i;
            }
            auto gpu = renderer.evaluateJets(points, tangents, PinRef{id, "out"}, diagnostics);
            ASSERT_TRUE(gpu) << what << " node " << id;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const ValueJet want = cpu->evaluateNodeJet(points[i], tangents, id).at(0);
                double scale = std::max(1.0, std::abs(want.value[0]));
                for (const Value& d : want.derivatives) scale = std::max(scale, std::abs(d[0]));
                EXPECT_NEAR((*gpu)[i].value[0], want.value[0], kTolerance * scale) << what << " node " << id << " value at point " << i;
                for (std::size_t k = 0; k < 2; ++k)
                    EXPECT_NEAR((*gpu)[i].derivatives[k][0], want.derivatives[k][0], 1e-3 * scale)
                        << what << " node " << id << " derivative " << k << " at point " << i;
            }
            if (HasFailure()) return;
        }
    }
};

TEST_F(PerlinBatchTest, TheGeneratedCodeHasOneNoiseCallSitePerFunction) {
    const PerlinGraph t = perlinGraph(64, false, 1);
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics));
    const std::string& code = renderer.material().code;
    // The displacement's value and jet functions: one call each, for all 64 nodes.
    EXPECT_EQ(occurrences(code, "relevo_perlinFractal("), 1);
    EXPECT_EQ(occurrences(code, "relevo_perlinFractalJet("), 1);
    EXPECT_EQ(occurrences(code, "uniform float u_perlin_frequency[64];"), 1);
    EXPECT_EQ(occurrences(code, "node_noise("), 0);
    // Each node's parameters are bound to its array elements.
    int frequencies = 0;
    for (const UniformBinding& u : renderer.material().uniforms) frequencies += u.param == "frequency" && u.name.rfind("u_perlin_frequency[", 0) == 0;
    EXPECT_EQ(frequencies, 64);
    // Two nodes are not a batch: their own snippets and uniforms, as before.
    const PerlinGraph two = perlinGraph(2, false, 1);
    ASSERT_TRUE(renderer.setGraph(two.graph, diagnostics));
    EXPECT_EQ(occurrences(renderer.material().code, "relevo_perlinFractal("), 0);
    EXPECT_EQ(occurrences(renderer.material().code, "u_perlin_"), 0);
}

TEST_F(PerlinBatchTest, BatchesWithASharedPointMatchTheCpu) { compare(perlinGraph(9, false, 7), "shared point"); }

TEST_F(PerlinBatchTest, BatchesWithAPointPerNodeMatchTheCpu) { compare(perlinGraph(10, true, 8), "point per node"); }

// A batch in the base colour's function too: three noise nodes combined into the colour, one of
// them shared with the displacement's batch (one slot, read by both functions).
TEST_F(PerlinBatchTest, TheBaseColoursBatchMatchesTheCpu) {
    Graph g;
    GraphBuilder b(g);
    std::mt19937 rng(21);
    const NodeId a = b.add("turbulence"), c = b.add("fbm"), d = b.add("noise"), e = b.add("ridged_multifractal");
    for (NodeId id : {a, c, d, e}) randomiseParams(g, id, rng);
    const NodeId combine = b.add("combine"), out = b.add("output"), sum = b.add("add"), sum2 = b.add("add");
    b.link(a, "out", combine, "x");
    b.link(c, "out", combine, "y");
    b.link(d, "out", combine, "z");
    b.link(combine, "out", out, "base_color");
    b.link(a, "out", sum, "a");
    b.link(e, "out", sum, "b");
    b.link(sum, "out", sum2, "a");
    b.link(c, "out", sum2, "b");
    b.link(sum2, "out", out, "displacement");
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(g, diagnostics));
    EXPECT_EQ(occurrences(renderer.material().code, "relevo_perlinFractal("), 2);  // the displacement's and the colour's
    auto cpu = Evaluator::create(g, diagnostics, nullptr, {});
    ASSERT_TRUE(cpu);
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 3.0, 5);
    for (const char* pin : {"displacement", "base_color"}) {
        auto gpu = renderer.evaluate(points, PinRef{out, pin}, diagnostics);
        ASSERT_TRUE(gpu) << pin;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const MaterialSample want = cpu->evaluate(points[i]);
            const std::array<double, 3> expected =
                std::string(pin) == "displacement" ? std::array<double, 3>{want.displacement, 0, 0} : want.baseColor;
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR((*gpu)[i][k], expected[k], kTolerance * std::max(1.0, std::abs(expected[k]))) << pin << "[" << k << "] at point " << i;
        }
    }
}

TEST_F(PerlinBatchTest, AParameterEditReachesTheNodesArrayElement) {
    PerlinGraph t = perlinGraph(6, false, 9);
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics));
    const std::string before = renderer.material().code;
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 3.0, 99);
    for (NodeId edited : {t.noise[0], t.noise[3], t.noise[5]}) {  // noise, ridged multifractal, fBm
        Node& node = *t.graph.findNode(edited);
        node.params["frequency"] = ParamValue::makeFloat(2.75);
        node.params["amplitude"] = ParamValue::makeFloat(-0.6);
        if (node.type == "ridged_multifractal") node.params["offset"] = ParamValue::makeFloat(0.7);
        if (node.type == "noise") node.params["offset"] = ParamValue::makeVec3(0.25, -1.5, 3.0);
        ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics));
        EXPECT_EQ(renderer.material().code, before) << "a parameter edit keeps the program";
        auto cpu = Evaluator::create(t.graph, diagnostics, nullptr, {});
        ASSERT_TRUE(cpu);
        auto gpu = renderer.evaluate(points, std::nullopt, diagnostics);
        ASSERT_TRUE(gpu);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double want = cpu->evaluate(points[i]).displacement;
            EXPECT_NEAR((*gpu)[i][0], want, kTolerance * std::max(1.0, std::abs(want))) << "after editing node " << edited << ", point " << i;
        }
    }
}

}  // namespace
}  // namespace relevo::render_test
