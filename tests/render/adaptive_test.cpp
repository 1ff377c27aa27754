// Adaptive tessellation on llvmpipe: no cracks between patches at extreme level differences, patch
// culling changes no pixel (and culls), and adaptive levels at 1 pixel per edge agree with a
// uniform tessellation that is already finer than a pixel.
#include "app/gl/gpu_timer.h"
#include "core/graph_builder.h"
#include "core/patch_grid.h"
#include "tests/render/render_test_support.h"

namespace relevo::render_test {
namespace {

constexpr std::array<float, 4> kWhite{1.0f, 1.0f, 1.0f, 0.0f};

std::unique_ptr<MaterialRenderer> rendererFor(const Graph& graph, int maxTessLevel) {
    auto renderer = std::make_unique<MaterialRenderer>(nullptr, std::string(), maxTessLevel);
    Diagnostics diagnostics;
    EXPECT_TRUE(renderer->setGraph(graph, diagnostics));
    return renderer;
}

RenderSettings adaptiveSettings(const Graph& graph, SurfaceKind surface, double pixelsPerEdge) {
    RenderSettings s = renderSettingsFor(graph.settings);
    s.surface = surface;
    s.tessMode = TessMode::Adaptive;
    s.spacing = TessSpacing::FractionalEven;
    s.pixelsPerEdge = pixelsPerEdge;
    s.shading = Shading::Normals;
    return s;
}

std::uint64_t trianglesOf(MaterialRenderer& renderer, const RenderSettings& s, const OrbitCamera& camera, int width, int height) {
    std::uint64_t triangles = 0;
    auto counts = gl::PipelineStatistics::measure([&] { drawVariant(renderer, ProgramKind::Tessellated, s, camera, width, height); });
    if (counts) triangles = counts->primitivesGenerated;
    return triangles;
}

class AdaptiveTest : public RenderTest {};

TEST_F(AdaptiveTest, TheCrackFinderSeesAOnePixelGap) {
    Image image{8, 8, std::vector<std::uint8_t>(8 * 8 * 4, 255)};
    for (int y = 0; y < 8; ++y) image.rgba[(static_cast<std::size_t>(y) * 8 + 4) * 4 + 3] = 0;  // a gap down column 4
    EXPECT_EQ(enclosedBackgroundPixels(image), 0);  // it reaches the border: not a crack
    image.rgba[(0 * 8 + 4) * 4 + 3] = 255;
    image.rgba[(7 * 8 + 4) * 4 + 3] = 255;
    EXPECT_EQ(enclosedBackgroundPixels(image), 6);
}

// Close views of a plane at a grazing angle and of a sphere, with a rough relief, at 0.5 pixels per
// edge (levels from 64 near the eye down to a few far away) and at 40 (levels between 1 and 4, where
// neighbours differ most in relative terms), detail cap off: no background pixel shows through.
TEST_F(AdaptiveTest, NoCracksBetweenPatchesAtExtremeLevels) {
    Graph bumps;
    GraphBuilder b(bumps);
    const NodeId noise = b.add("noise");
    b.set(noise, "frequency", ParamValue::makeFloat(5.0)).set(noise, "amplitude", ParamValue::makeFloat(0.12));
    b.link(noise, "out", b.add("output"), "displacement");
    auto renderer = rendererFor(bumps, maxTessLevel());
    struct Case {
        SurfaceKind surface;
        OrbitCamera camera;
    };
    const Case cases[] = {{SurfaceKind::Plane, cameraAt(20.0, 18.0, 1.4)}, {SurfaceKind::Plane, cameraAt(45.0, 60.0, 2.5)},
                          {SurfaceKind::Sphere, cameraAt(30.0, 25.0, 2.2)}, {SurfaceKind::Sphere, cameraAt(10.0, 80.0, 4.0)}};
    for (const Case& c : cases)
        for (double pixelsPerEdge : {0.5, 40.0}) {
            RenderSettings s = adaptiveSettings(bumps, c.surface, pixelsPerEdge);
            s.detailCap = false;
            const Image image = drawVariant(*renderer, ProgramKind::Tessellated, s, c.camera, 200, 150, kWhite);
            ASSERT_EQ(image.width, 200);
            EXPECT_GT(countDifferent(coverageMask(image), std::vector<bool>(200 * 150, false)), 200 * 150 / 10);
            EXPECT_EQ(enclosedBackgroundPixels(image), 0)
                << surfaceName(c.surface) << " at " << pixelsPerEdge << " px per edge, elevation " << c.camera.elevationDegrees;
        }
}

// Frustum and back-patch culling only drop patches no pixel of which is visible: the image is the
// same byte for byte, and fewer triangles are drawn where culling can act: close views leave patches
// outside the frustum on every surface, and a sphere or torus that fills the view (a fine grid,
// gentle relief) has its back facing away.
TEST_F(AdaptiveTest, CullingChangesNoPixelAndDropsPatches) {
    Graph lumpy = loadPresetGraph(sourceDir() / "materials" / "lumpy.json");
    lumpy.settings.heightScale = 0.2;
    auto renderer = rendererFor(lumpy, maxTessLevel());
    struct Case {
        SurfaceKind surface;
        OrbitCamera camera;
        bool culls;
    };
    const Case cases[] = {
        {SurfaceKind::Sphere, cameraAt(75.0, 10.0, 1.7), true},   {SurfaceKind::Cylinder, cameraAt(75.0, 10.0, 1.7), true},
        {SurfaceKind::Torus, cameraAt(75.0, 10.0, 1.7), true},    {SurfaceKind::Plane, cameraAt(75.0, 10.0, 1.7), true},
        {SurfaceKind::Sphere, cameraAt(30.0, 25.0, 3.2), true},   {SurfaceKind::Torus, cameraAt(30.0, 70.0, 2.6), true},
        {SurfaceKind::Cylinder, cameraAt(30.0, 25.0, 5.0), false}, {SurfaceKind::Plane, cameraAt(30.0, -40.0, 4.0), false},
    };
    for (const Case& c : cases) {
        RenderSettings s = adaptiveSettings(lumpy, c.surface, 4.0);
        s.cullPatches = true;
        const Image culled = drawVariant(*renderer, ProgramKind::Tessellated, s, c.camera, 480, 360, kWhite);
        const std::uint64_t culledTriangles = trianglesOf(*renderer, s, c.camera, 480, 360);
        s.cullPatches = false;
        const Image all = drawVariant(*renderer, ProgramKind::Tessellated, s, c.camera, 480, 360, kWhite);
        const std::uint64_t allTriangles = trianglesOf(*renderer, s, c.camera, 480, 360);
        const std::string what = std::string(surfaceName(c.surface)) + " at distance " + std::to_string(c.camera.distance);
        ASSERT_EQ(culled.rgba.size(), all.rgba.size());
        EXPECT_GT(countDifferent(coverageMask(all), std::vector<bool>(480 * 360, false)), 480 * 360 / 20) << what;
        EXPECT_TRUE(culled.rgba == all.rgba) << what << ": " << compareImages(culled, all, 0).fractionOver * 100 << "% differ";
        if (c.culls) EXPECT_LT(culledTriangles, allTriangles) << what;
        else EXPECT_LE(culledTriangles, allTriangles) << what;
    }
}

// Where the uniform tessellation is already finer than a pixel (2 × 4 patches at level 64 on a
// sphere 60 pixels wide: 0.75 pixels per edge), adaptive levels at 1 pixel per edge (detail cap
// off) draw the same surface with fewer triangles: the covered pixels agree but for a few along the
// silhouette, and the shading (normals) within 2/255 on average.
TEST_F(AdaptiveTest, OnePixelPerEdgeMatchesASubPixelUniformTessellation) {
    for (const char* name : {"lumpy", "perlin"}) {
        const Graph graph = loadPresetGraph(sourceDir() / "materials" / (std::string(name) + ".json"));
        auto renderer = rendererFor(graph, maxTessLevel());
        const OrbitCamera camera = cameraAt(30.0, 25.0, 5.5);
        RenderSettings adaptive = adaptiveSettings(graph, SurfaceKind::Sphere, 1.0);
        adaptive.detailCap = false;
        RenderSettings uniform = adaptive;
        uniform.tessMode = TessMode::Uniform;
        uniform.spacing = TessSpacing::Equal;
        uniform.patches = {2, 4};
        uniform.tessInner = uniform.tessOuter = 64;
        const Image a = drawVariant(*renderer, ProgramKind::Tessellated, adaptive, camera, 160, 120, kWhite);
        const Image u = drawVariant(*renderer, ProgramKind::Tessellated, uniform, camera, 160, 120, kWhite);
        const auto mask = coverageMask(u);
        const int covered = countDifferent(mask, std::vector<bool>(mask.size(), false));
        ASSERT_GT(covered, 2000) << name;
        EXPECT_LT(countDifferent(coverageMask(a), mask), covered / 100) << name;
        const ImageDifference d = compareImages(a, u, 24, &mask);
        EXPECT_LT(d.meanAbs, 2.0) << name;
        EXPECT_LT(d.fractionOver, 0.01) << name;
        EXPECT_LT(trianglesOf(*renderer, adaptive, camera, 160, 120), trianglesOf(*renderer, uniform, camera, 160, 120)) << name;
    }
}

}  // namespace
}  // namespace relevo::render_test
