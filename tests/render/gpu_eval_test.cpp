// Issue test 2: the GPU evaluation (MaterialRenderer::evaluate with a probe) matches the CPU
// reference evaluator for every output of every node type, and the thesis's displacements match.
// Tolerance: |gpu − cpu| ≤ 1e-4 · max(1, |cpu|) — 1e-4 absolute for values up to 1, relative
// beyond (pow, remap and the vec3 constants reach a few units; float32 keeps ~7 digits).
#include <cmath>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/validate.h"
#include "render_test_support.h"

namespace relevo::render_test {
namespace {

constexpr double kTolerance = 1e-4;
constexpr int kPoints = 48;

double allowed(double cpu) { return kTolerance * std::max(1.0, std::abs(cpu)); }

std::string pointText(const SurfacePoint& p) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "p=(%.6g, %.6g, %.6g) uv=(%.6g, %.6g) n=(%.4g, %.4g, %.4g)", p.position[0], p.position[1],
                  p.position[2], p.uv[0], p.uv[1], p.normal[0], p.normal[1], p.normal[2]);
    return buffer;
}

class GpuEvalTest : public RenderTest {
protected:
    // Compares every probed output of node `id` on the points; returns the number of values compared.
    int compareNode(MaterialRenderer& renderer, const Evaluator& cpu, const Graph& graph, NodeId id,
                    const std::vector<SurfacePoint>& points, const std::string& what) {
        const Node& node = *graph.findNode(id);
        const NodeDef& def = *findNodeDef(node.type);
        int compared = 0;
        if (def.type == kOutputNodeType) {
            // The output node has no outputs; its input pins are probed instead.
            for (const char* pin : {"displacement", "base_color"}) {
                Diagnostics diagnostics;
                auto gpu = renderer.evaluate(points, PinRef{id, pin}, diagnostics);
                EXPECT_TRUE(gpu) << what << "." << pin << ": " << (diagnostics.empty() ? "" : formatDiagnostic(diagnostics[0]));
                if (!gpu) continue;
                for (std::size_t i = 0; i < points.size(); ++i) {
                    const MaterialSample s = cpu.evaluate(points[i]);
                    const std::array<double, 3> want = std::string(pin) == "displacement"
                                                           ? std::array<double, 3>{s.displacement, 0, 0}
                                                           : s.baseColor;
                    for (int c = 0; c < 3; ++c, ++compared)
                        EXPECT_NEAR((*gpu)[i][c], want[c], allowed(want[c])) << what << "." << pin << "[" << c << "] at " << pointText(points[i]);
                }
            }
            return compared;
        }
        for (std::size_t o = 0; o < def.outputs.size(); ++o) {
            Diagnostics diagnostics;
            auto gpu = renderer.evaluate(points, PinRef{id, def.outputs[o].name}, diagnostics);
            EXPECT_TRUE(gpu) << what << " output " << def.outputs[o].name;
            if (!gpu) continue;
            const int dims = dimension(cpu.validated().pinType(node, def.outputs[o]));
            EXPECT_GE(dims, 1);
            for (std::size_t i = 0; i < points.size(); ++i) {
                const std::vector<Value> values = cpu.evaluateNode(points[i], id);
                EXPECT_EQ(values.size(), def.outputs.size());
                if (values.size() != def.outputs.size()) return compared;
                for (int c = 0; c < 3; ++c, ++compared) {
                    // Components past the output's dimension are padded with zeros on the GPU.
                    const double want = c < dims ? values[o][c] : 0.0;
                    EXPECT_NEAR((*gpu)[i][c], want, allowed(want))
                        << what << " node " << id << "." << def.outputs[o].name << "[" << c << "] at " << pointText(points[i]);
                }
            }
        }
        return compared;
    }
};

TEST_F(GpuEvalTest, EveryNodeTypeMatchesTheCpuEvaluator) {
    FakeImageLoader images;
    addFakeImages(images);
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 4.0, 2012);
    int types = 0;
    for (const NodeDef& def : nodeLibrary()) {
        const NodeTypeGraph t = graphForNodeType(def);
        MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
        Diagnostics diagnostics;
        ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics)) << def.type;
        auto cpu = Evaluator::create(t.graph, diagnostics, &images, kFakeBaseDir);
        ASSERT_TRUE(cpu) << def.type;
        int compared = 0;
        for (NodeId id : t.subjects) compared += compareNode(renderer, *cpu, t.graph, id, points, def.type);
        EXPECT_GE(compared, kPoints * 3) << def.type;
        types += compared > 0;
        if (HasFailure()) return;  // one type's failure is enough detail
    }
    EXPECT_EQ(types, static_cast<int>(nodeLibrary().size()));
}

// Unlinked inputs read their inline values on the GPU as on the CPU, on both evaluation paths, and a
// new value is a parameter edit: the generated programs read it from a uniform.
TEST_F(GpuEvalTest, InlineValuesMatchTheCpuOnBothPaths) {
    Graph g;
    GraphBuilder b(g);
    const NodeId noise = b.add("noise"), multiply = b.add("multiply"), add = b.add("add"), mix = b.add("mix"), out = b.add("output");
    b.set(multiply, "b", ParamValue::makeVec3(0.3, 0.3, 0.3)).set(add, "b", ParamValue::makeVec3(-0.05, -0.05, -0.05));
    b.set(mix, "a", ParamValue::makeVec3(0.9, 0.2, 0.1)).set(mix, "b", ParamValue::makeVec3(0.1, 0.3, 0.8));
    b.set(out, "base_color", ParamValue::makeColor(0.5, 0.6, 0.7));
    b.link(noise, "out", multiply, "a").link(multiply, "out", add, "a").link(add, "out", out, "displacement");
    // A float into mix's t: the generic type resolves from links (float), so a and b read .x.
    b.link(noise, "out", mix, "t");
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 2.0, 77);
    for (EvaluationPath path : {EvaluationPath::Specialised, EvaluationPath::Interpreted}) {
        MaterialRenderer renderer(nullptr, {}, maxTessLevel());
        renderer.setEvaluationPath(path);
        Diagnostics d;
        ASSERT_TRUE(renderer.setGraph(g, d));
        auto cpu = Evaluator::create(g, d);
        ASSERT_TRUE(cpu);
        const std::string what = std::string(evaluationPathName(path));
        EXPECT_GE(compareNode(renderer, *cpu, g, add, points, what), kPoints * 3);
        EXPECT_GE(compareNode(renderer, *cpu, g, mix, points, what), kPoints * 3);
        EXPECT_GE(compareNode(renderer, *cpu, g, out, points, what), kPoints * 6);
    }
}

// The noise bases' enum choices beyond the defaults (the generated programs take them as constants:
// NodeDef::specialisedParams): every Voronoi feature, the other metrics, every fractal basis.
TEST_F(GpuEvalTest, NoiseBasisChoicesMatchTheCpuEvaluator) {
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 4.0, 77);
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>> cases;
    for (const char* type : {"voronoi", "voronoi_2d"}) {
        for (int feature = 0; feature < 5; ++feature) cases.push_back({type, {{"feature", feature}, {"metric", 0}}});
        for (int metric = 1; metric < 3; ++metric) cases.push_back({type, {{"feature", 2}, {"metric", metric}}});
    }
    for (int basis = 0; basis < 3; ++basis) cases.push_back({"fractal", {{"basis", basis}}});
    for (const auto& [type, choices] : cases) {
        NodeTypeGraph t = graphForNodeType(*findNodeDef(type));
        std::string what = type;
        for (const auto& [name, value] : choices) {
            for (NodeId id : t.subjects) t.graph.findNode(id)->params[name] = ParamValue::makeEnum(value);
            what += " " + name + "=" + std::to_string(value);
        }
        MaterialRenderer renderer(nullptr, {}, maxTessLevel());
        Diagnostics diagnostics;
        ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics)) << what;
        auto cpu = Evaluator::create(t.graph, diagnostics);
        ASSERT_TRUE(cpu) << what;
        int compared = 0;
        for (NodeId id : t.subjects) compared += compareNode(renderer, *cpu, t.graph, id, points, what);
        EXPECT_GE(compared, kPoints * 3) << what;
        if (HasFailure()) return;
    }
}

// The comparison must be able to fail: a GPU value from a different parameter than the CPU's is caught.
TEST_F(GpuEvalTest, AMismatchIsDetected) {
    Graph g = thesisLumpy();
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(g, diagnostics));
    g.findNode(1)->params["amplitude"] = ParamValue::makeFloat(0.21);
    auto cpu = Evaluator::create(g, diagnostics);
    ASSERT_TRUE(cpu);
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 4.0, 7);
    auto gpu = renderer.evaluate(points, std::nullopt, diagnostics);
    ASSERT_TRUE(gpu);
    int outside = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
        outside += std::abs((*gpu)[i][0] - cpu->evaluate(points[i]).displacement) > allowed(0.0);
    EXPECT_GT(outside, kPoints / 2);
}

// A probe may reach image nodes the material itself does not use (the editor previews any node):
// each must read its own image, not whichever texture sits on the unit the drawn material gave out.
TEST_F(GpuEvalTest, ProbedImageNodesReadTheirOwnImages) {
    FakeImageLoader images;
    images.add(resolvePath(kFakeBaseDir, "a.png"), testImage(5, 4, 1, 11));
    images.add(resolvePath(kFakeBaseDir, "b.png"), testImage(6, 3, 1, 23));
    Graph g;
    GraphBuilder b(g);
    const NodeId unused = b.add("image_height");  // not connected to the output: only probes see it
    b.set(unused, "path", ParamValue::makeString("a.png"));
    const NodeId used = b.add("image_height");
    b.set(used, "path", ParamValue::makeString("b.png"));
    b.link(used, "out", b.add("output"), "displacement");
    MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(g, diagnostics));
    auto cpu = Evaluator::create(g, diagnostics, &images, kFakeBaseDir);
    ASSERT_TRUE(cpu);
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 1.0, 5);
    for (NodeId id : {unused, used}) {
        auto gpu = renderer.evaluate(points, PinRef{id, "out"}, diagnostics);
        ASSERT_TRUE(gpu) << id;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double want = cpu->evaluateNode(points[i], id)[0][0];
            ASSERT_NEAR((*gpu)[i][0], want, allowed(want)) << "image node " << id << " at " << pointText(points[i]);
        }
    }
}

TEST_F(GpuEvalTest, ThesisDisplacementsMatchTheCpuEvaluator) {
    const std::vector<SurfacePoint> points = randomPoints(256, 4.0, 64);
    const std::pair<const char*, Graph> materials[] = {{"lumpy", thesisLumpy()}, {"marble", thesisMarble()}, {"ridge", thesisRidge()}};
    for (const auto& [name, graph] : materials) {
        MaterialRenderer renderer(nullptr, {}, maxTessLevel());
        Diagnostics diagnostics;
        ASSERT_TRUE(renderer.setGraph(graph, diagnostics)) << name;
        auto cpu = Evaluator::create(graph, diagnostics);
        ASSERT_TRUE(cpu) << name;
        auto gpu = renderer.evaluate(points, std::nullopt, diagnostics);
        ASSERT_TRUE(gpu) << name;
        double spread = 0.0, worst = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double want = cpu->evaluate(points[i]).displacement;
            spread = std::max(spread, std::abs(want));
            worst = std::max(worst, std::abs((*gpu)[i][0] - want));
            EXPECT_NEAR((*gpu)[i][0], want, allowed(want)) << name << " at " << pointText(points[i]);
            EXPECT_EQ((*gpu)[i][1], 0.0);
            EXPECT_EQ((*gpu)[i][2], 0.0);
        }
        EXPECT_GT(spread, 0.01) << name << " is flat on the test points: the comparison would prove nothing";
        RecordProperty(std::string(name) + "_max_error", std::to_string(worst));
    }
}

}  // namespace
}  // namespace relevo::render_test
