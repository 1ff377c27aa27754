// The mesh program (ProgramKind::Mesh) on llvmpipe: a mesh of the sphere draws what the parametric
// sphere draws, no crack opens along its uv seam or at its poles (and one does when the seam's
// directions are not shared), and its exact normals match the CPU reference's gradient.
#include <cmath>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "tests/render/render_test_support.h"
#include "tests/render/test_meshes.h"

namespace relevo::render_test {
namespace {

class MeshRenderTest : public RenderTest {};

// h = amplitude · |noise(frequency · p)| + lift (≥ lift: the displaced sphere covers the undisplaced one)
// plus value noise over uv when withUv.
Graph bumpyGraph(double frequency, double amplitude, bool withUv, double uvFrequency = 12.0) {
    Graph graph;
    GraphBuilder b(graph);
    const NodeId noise = b.add("noise");
    b.set(noise, "frequency", ParamValue::makeFloat(frequency)).set(noise, "amplitude", ParamValue::makeFloat(amplitude));
    NodeId height = noise;
    if (withUv) {
        const NodeId uvNoise = b.add("value_noise_2d");
        b.set(uvNoise, "frequency", ParamValue::makeFloat(uvFrequency)).set(uvNoise, "amplitude", ParamValue::makeFloat(0.5 * amplitude));
        height = b.add("add");
        b.link(noise, "out", height, "a").link(uvNoise, "out", height, "b");
    }
    const NodeId output = b.add("output");
    b.link(height, "out", output, "displacement");
    graph.settings.heightScale = 0.1;
    return graph;
}

std::unique_ptr<MaterialRenderer> rendererFor(const Graph& graph, int maxTessLevel, const TriangleMesh& mesh) {
    auto renderer = std::make_unique<MaterialRenderer>(nullptr, std::string(), maxTessLevel);
    Diagnostics diagnostics;
    EXPECT_TRUE(renderer->setGraph(graph, diagnostics));
    EXPECT_TRUE(renderer->setMesh(std::make_shared<const TriangleMesh>(mesh)));
    return renderer;
}

RenderSettings meshSettings(const Graph& graph, TessMode mode) {
    RenderSettings s = renderSettingsFor(graph.settings);
    useTessMode(s, mode);
    s.refineSteps = 0;  // the mesh program shades the interpolated point; compare like with like
    s.tessInner = s.tessOuter = 16;
    s.pixelsPerEdge = 2.0;
    s.shading = Shading::Normals;
    return s;
}

TEST_F(MeshRenderTest, ASphereMeshDrawsWhatTheParametricSphereDraws) {
    const Graph graph = bumpyGraph(4.0, 0.6, true);
    auto renderer = rendererFor(graph, maxTessLevel(), uvSphereMesh(96, 192));
    const RenderSettings s = meshSettings(graph, TessMode::Adaptive);
    const OrbitCamera camera = cameraAt(30, 20, 3.2);
    const Image mesh = drawVariant(*renderer, ProgramKind::Mesh, s, camera, 240, 180);
    const Image sphere = drawVariant(*renderer, ProgramKind::Tessellated, s, camera, 240, 180);
    const std::vector<bool> both = [&] {
        std::vector<bool> m = coverageMask(mesh), p = coverageMask(sphere);
        EXPECT_LT(countDifferent(m, p), 0.01 * 240 * 180) << "the silhouettes differ";
        for (std::size_t i = 0; i < m.size(); ++i) m[i] = m[i] && p[i];
        return m;
    }();
    // Normals as colours: the faceted mesh's interpolated point is within a hair of the sphere's.
    const ImageDifference d = compareImages(mesh, sphere, 12, &both);
    EXPECT_GT(d.compared, 15000);
    EXPECT_LT(d.meanAbs, 3.0);
    EXPECT_LT(d.fractionOver, 0.03);
}

TEST_F(MeshRenderTest, NoCrackOpensAtTheSeamOrThePoles) {
    const Graph graph = bumpyGraph(5.0, 1.5, false);
    for (TessMode mode : {TessMode::Uniform, TessMode::Adaptive}) {
        const RenderSettings s = meshSettings(graph, mode);
        int tiltedCracks = 0;
        // The seam (v = 0: the +x side, seen from azimuth 0) and both poles, each on the half of the
        // sphere facing the camera, so background shows through a crack.
        for (const OrbitCamera& camera : {cameraAt(0, 10, 3.0), cameraAt(0, 80, 3.0), cameraAt(20, -80, 3.0)}) {
            const glm::vec3 towards = camera.eye();
            auto shared = rendererFor(graph, maxTessLevel(), facingHalf(uvSphereMesh(12, 24), towards));
            auto tilted = rendererFor(graph, maxTessLevel(), facingHalf(uvSphereMesh(12, 24, true), towards));
            const Image img = drawVariant(*shared, ProgramKind::Mesh, s, camera, 200, 200);
            EXPECT_EQ(enclosedBackgroundPixels(img), 0)
                << "mode " << int(mode) << ", camera elevation " << camera.elevationDegrees;
            tiltedCracks += enclosedBackgroundPixels(drawVariant(*tilted, ProgramKind::Mesh, s, camera, 200, 200));
        }
        EXPECT_GT(tiltedCracks, 0) << "directions that differ at the seam must open a crack the test sees";
    }
}

TEST_F(MeshRenderTest, ExactNormalsMatchTheCpuGradient) {
    // The plane mesh seen from above: at each pixel's uv the point is (2u − 1, 2v − 1, 0), moving one
    // unit along x moves uv by (½, 0), and the displaced normal is (−H h_x, −H h_y, 1) normalised.
    // Low frequencies: the uv read back from 8 bits is up to 1/510 off the shaded one.
    Graph graph = bumpyGraph(1.5, 1.0, true, 3.0);
    graph.settings.heightScale = 0.3;
    auto renderer = rendererFor(graph, maxTessLevel(), planeMesh(8));
    RenderSettings s = meshSettings(graph, TessMode::Adaptive);
    const OrbitCamera camera = cameraAt(0, 89.9, 3.4);
    const Image normals = drawVariant(*renderer, ProgramKind::Mesh, s, camera, 160, 160);
    RenderSettings differences = s;
    differences.normalSource = NormalSource::FiniteDifferences;
    differences.normalEpsilon = 1e-3;
    // The thesis's forward differences of the same graph agree with the jet.
    const ImageDifference d = compareImages(normals, drawVariant(*renderer, ProgramKind::Mesh, differences, camera, 160, 160), 3);
    EXPECT_LT(d.fractionOver, 0.01);
    s.shading = Shading::SurfaceUv;
    const Image uvs = drawVariant(*renderer, ProgramKind::Mesh, s, camera, 160, 160);
    Diagnostics diagnostics;
    const auto evaluator = Evaluator::create(graph, diagnostics);
    ASSERT_TRUE(evaluator);
    const std::vector<SurfaceTangent> tangents{{{1, 0, 0}, {0.5, 0}, {0, 0, 0}}, {{0, 1, 0}, {0, 0.5}, {0, 0, 0}}};
    int compared = 0, far = 0;
    double worst = 0;
    for (int y = 0; y < 160; y += 3)
        for (int x = 0; x < 160; x += 3) {
            if (normals.at(x, y, 3) == 0) continue;
            const double u = uvs.at(x, y, 0) / 255.0, v = uvs.at(x, y, 1) / 255.0;
            const SurfacePoint p{{2 * u - 1, 2 * v - 1, 0}, {u, v}, {0, 0, 1}};
            const MaterialJet jet = evaluator->evaluateJet(p, tangents);
            const double H = graph.settings.heightScale;
            glm::dvec3 n(-H * jet.derivatives[0], -H * jet.derivatives[1], 1.0);
            n = glm::normalize(n);
            double error = 0;
            for (int c = 0; c < 3; ++c) error = std::max(error, std::abs(normals.at(x, y, c) / 255.0 * 2.0 - 1.0 - n[c]));
            // 8-bit uv and normals: the uv read back is within 1/510 of the shaded one.
            worst = std::max(worst, error);
            far += error > 0.02;
            ++compared;
        }
    EXPECT_GT(compared, 1000);
    EXPECT_LT(far, compared / 100) << "worst " << worst;
}

}  // namespace
}  // namespace relevo::render_test
