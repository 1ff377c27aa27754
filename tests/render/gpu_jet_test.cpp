// Issue #12 item 7: the GPU's jets (relevo_probeJet, the generated *_jet functions of every node type)
// against the CPU reference's forward-mode derivatives (Evaluator::evaluateNodeJet), for every output
// of every node type at random points with random valid parameters, along partial and mixed tangents.
// Tolerance: |gpu − cpu| ≤ 1e-3 · max(1, |cpu|, the jet's largest derivative) — float32 keeps ~7
// digits, and a derivative's rounding error scales with the largest term it sums.
#include <cmath>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "render_test_support.h"

namespace relevo::render_test {
namespace {

constexpr double kTolerance = 1e-3;
constexpr int kPoints = 40;

// Two tangents per GPU pass: d/dx d/dy, d/dz d/du, d/dv and a mixed tangent that also moves the normal.
std::vector<std::array<SurfaceTangent, 2>> tangentPairs() {
    const std::vector<SurfaceTangent> partial = partialTangents(true);
    SurfaceTangent mixed;
    mixed.position = {0.3, -0.5, 0.8};
    mixed.uv = {0.7, -0.2};
    mixed.normal = {-0.4, 0.6, 0.1};
    return {{partial[0], partial[1]}, {partial[2], partial[3]}, {partial[4], mixed}};
}

class GpuJetTest : public RenderTest {
protected:
    // Compares the jets of every output of node `id` (output node: its input pins); returns the
    // number of derivative components compared.
    int compareNode(MaterialRenderer& renderer, const Evaluator& cpu, const Graph& graph, NodeId id,
                    const std::vector<SurfacePoint>& points, const std::string& what) {
        const Node& node = *graph.findNode(id);
        const NodeDef& def = *findNodeDef(node.type);
        if (def.type == kOutputNodeType) return 0;  // its inputs are other nodes' outputs, compared there
        int compared = 0;
        for (const auto& pair : tangentPairs()) {
            for (std::size_t o = 0; o < def.outputs.size(); ++o) {
                Diagnostics diagnostics;
                auto gpu = renderer.evaluateJets(points, pair, PinRef{id, def.outputs[o].name}, diagnostics);
                EXPECT_TRUE(gpu) << what << " output " << def.outputs[o].name;
                if (!gpu) continue;
                const int dims = dimension(cpu.validated().pinType(node, def.outputs[o]));
                for (std::size_t i = 0; i < points.size(); ++i) {
                    const std::vector<ValueJet> jets = cpu.evaluateNodeJet(points[i], pair, id);
                    EXPECT_EQ(jets.size(), def.outputs.size());
                    if (jets.size() != def.outputs.size()) return compared;
                    const ValueJet& want = jets[o];
                    double scale = 1.0;
                    for (int c = 0; c < dims; ++c) {
                        scale = std::max(scale, std::abs(want.value[c]));
                        for (const Value& d : want.derivatives) scale = std::max(scale, std::abs(d[c]));
                    }
                    for (int c = 0; c < dims; ++c) {
                        EXPECT_NEAR((*gpu)[i].value[c], want.value[c], kTolerance * scale) << what << " value";
                        for (std::size_t k = 0; k < 2; ++k, ++compared)
                            EXPECT_NEAR((*gpu)[i].derivatives[k][c], want.derivatives[k][c], kTolerance * scale)
                                << what << " node " << id << "." << def.outputs[o].name << "[" << c << "] tangent " << k;
                    }
                }
            }
        }
        return compared;
    }
};

TEST_F(GpuJetTest, EveryNodeTypesDerivativesMatchTheCpu) {
    FakeImageLoader images;
    addFakeImages(images);
    int types = 0;
    for (const NodeDef& def : nodeLibrary()) {
        // Each type its own draws: adding a node type does not change another's parameters.
        std::mt19937 rng(1212u + static_cast<unsigned>(std::hash<std::string>{}(def.type) & 0xffffu));
        int compared = 0;
        for (int trial = 0; trial < 3; ++trial) {
            NodeTypeGraph t = graphForNodeType(def);
            for (NodeId id : t.subjects) randomiseParams(t.graph, id, rng);
            MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
            Diagnostics diagnostics;
            ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics)) << def.type;
            auto cpu = Evaluator::create(t.graph, diagnostics, &images, kFakeBaseDir);
            ASSERT_TRUE(cpu) << def.type;
            const std::vector<SurfacePoint> points = randomPoints(kPoints, 4.0, 77 + static_cast<unsigned>(trial));
            for (NodeId id : t.subjects) compared += compareNode(renderer, *cpu, t.graph, id, points, def.type);
            if (HasFailure()) return;  // one type's failure is enough detail
        }
        EXPECT_TRUE(def.type == kOutputNodeType || compared >= 3 * kPoints * 2) << def.type;
        types += compared > 0 || def.type == kOutputNodeType;
    }
    EXPECT_EQ(types, static_cast<int>(nodeLibrary().size()));
}

// The shipped presets' displacement jets (relevo_displacementJet through the probe) match the CPU's.
TEST_F(GpuJetTest, ShippedPresetsDisplacementDerivativesMatchTheCpu) {
    for (const auto& path : shippedPresets()) {
        const Graph graph = loadPresetGraph(path);
        MaterialRenderer renderer(nullptr, path.parent_path().string(), maxTessLevel());
        Diagnostics diagnostics;
        if (!renderer.setGraph(graph, diagnostics)) continue;  // presets with images: covered per node type
        auto cpu = Evaluator::create(graph, diagnostics, nullptr, path.parent_path().string());
        if (!cpu) continue;
        const std::vector<SurfacePoint> points = randomPoints(64, 1.2, 3);
        const auto pair = tangentPairs()[0];
        auto gpu = renderer.evaluateJets(points, pair, std::nullopt, diagnostics);
        ASSERT_TRUE(gpu) << path;
        double largest = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const MaterialJet want = cpu->evaluateJet(points[i], pair);
            const double scale = std::max({1.0, std::abs(want.derivatives[0]), std::abs(want.derivatives[1])});
            largest = std::max(largest, scale);
            for (std::size_t k = 0; k < 2; ++k)
                EXPECT_NEAR((*gpu)[i].derivatives[k][0], want.derivatives[k], kTolerance * scale) << path << " tangent " << k;
        }
        EXPECT_GT(largest, 0.0) << path;
    }
}

// The comparison can fail: the GPU's jet of a graph with another frequency is caught.
TEST_F(GpuJetTest, AWrongDerivativeIsDetected) {
    Graph g;
    GraphBuilder b(g);
    const NodeId noise = b.add("noise");
    b.link(noise, "out", b.add("output"), "displacement");
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(g, diagnostics));
    g.findNode(noise)->params["frequency"] = ParamValue::makeFloat(1.01);
    auto cpu = Evaluator::create(g, diagnostics);
    ASSERT_TRUE(cpu);
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 2.0, 9);
    const auto pair = tangentPairs()[0];
    auto gpu = renderer.evaluateJets(points, pair, std::nullopt, diagnostics);
    ASSERT_TRUE(gpu);
    int outside = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
        outside += std::abs((*gpu)[i].derivatives[0][0] - cpu->evaluateJet(points[i], pair).derivatives[0]) > kTolerance;
    EXPECT_GT(outside, kPoints / 2);
}

}  // namespace
}  // namespace relevo::render_test
