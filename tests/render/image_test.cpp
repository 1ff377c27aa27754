// Issue tests 4–6: golden images of every surface × variant, silhouettes (tessellation has true
// ones, POM keeps the base shell's), and tessellation vs POM agreement on the plane head-on.
#include <cstdlib>

#include "core/graph_builder.h"
#include "core/surface.h"
#include "render_test_support.h"

namespace relevo::render_test {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr int kBakeSize = 64;
constexpr std::array<float, 4> kBackground{0.09f, 0.09f, 0.11f, 1.0f};

struct Scene {
    std::unique_ptr<MaterialRenderer> renderer;
    RenderSettings settings;
};

// The graph baked at kBakeSize with the settings' surface; heightRange set from the bake.
Scene makeScene(const Graph& graph, SurfaceKind surface, int maxTessLevel) {
    Scene s;
    s.renderer = std::make_unique<MaterialRenderer>(nullptr, std::string(), maxTessLevel);
    Diagnostics diagnostics;
    EXPECT_TRUE(s.renderer->setGraph(graph, diagnostics));
    s.settings = renderSettingsFor(graph.settings);
    s.settings.surface = surface;
    s.settings.tessInner = s.settings.tessOuter = 32;
    s.settings.pomTessLevel = 16;
    auto maps = s.renderer->bake(kBakeSize, s.settings, diagnostics);
    EXPECT_TRUE(maps);
    if (maps) s.settings.heightRange = {maps->hmin, maps->hmax};
    return s;
}

OrbitCamera framedCamera(const RenderSettings& settings, double azimuth, double elevation) {
    OrbitCamera camera;
    camera.azimuthDegrees = azimuth;
    camera.elevationDegrees = elevation;
    const double relief = settings.heightScale * std::max(std::abs(settings.heightRange[0]), std::abs(settings.heightRange[1]));
    camera.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) + relief, camera.fovYDegrees, 0.85);
    return camera;
}

bool refreshing() {
    const char* v = std::getenv("RELEVO_REFRESH_GOLDENS");
    return v && std::string(v) == "1";
}

// [SECTION] 4. Golden images
// Tolerance (llvmpipe versions differ in rasterisation and transcendental precision, not in
// shading): the mean absolute difference per RGB channel must stay below 2/255 and fewer than 1%
// of the pixels may differ by more than 24/255 in any channel.
constexpr double kGoldenMeanAbs = 2.0;
constexpr double kGoldenFractionOver = 0.01;
constexpr int kGoldenThreshold = 24;

struct GoldenCase {
    SurfaceKind surface;
    ProgramKind variant;
};

// The shipped lumpy in the default light grey, so that these images measure shape and shading, not
// the preset's choice of colour.
Graph greyLumpy() {
    Graph g = loadPresetGraph(sourceDir() / "materials" / "lumpy.json");
    for (Node& n : g.nodes)
        if (n.type == kOutputNodeType) n.params.erase("base_color");
    return g;
}

class GoldenTest : public RenderTest, public ::testing::WithParamInterface<GoldenCase> {};

std::string goldenName(const GoldenCase& c) {
    return std::string(surfaceName(c.surface)) + "_" + (c.variant == ProgramKind::Tessellated ? "tess" : "pom");
}

TEST_P(GoldenTest, MatchesTheReferenceImage) {
    const GoldenCase c = GetParam();
    // The thesis's lumpy (0.2 · noise(2p)) at height scale 0.5: relief visible on every surface.
    Graph graph = greyLumpy();
    graph.settings.heightScale = 0.5;
    Scene scene = makeScene(graph, c.surface, maxTessLevel());
    const Image image = drawVariant(*scene.renderer, c.variant, scene.settings, framedCamera(scene.settings, 30.0, 25.0),
                                    kWidth, kHeight, kBackground);
    ASSERT_EQ(image.width, kWidth);
    const auto golden = testDir() / "golden" / (goldenName(c) + ".png");
    std::string error;
    if (refreshing()) {
        ASSERT_TRUE(writePng(golden, image, error)) << error;
        std::cout << "wrote " << golden.string() << "\n";
        return;
    }
    const auto actualPath = freshTempDir("golden_" + goldenName(c)) / (goldenName(c) + ".png");
    writePng(actualPath, image, error);
    ASSERT_TRUE(std::filesystem::exists(golden))
        << golden << " is missing; create it with `cmake --build <build> --target refresh-goldens` and look at it. Actual: "
        << actualPath;
    const auto reference = readPng(golden, error);
    ASSERT_TRUE(reference) << error;
    ASSERT_EQ(reference->width, kWidth);
    ASSERT_EQ(reference->height, kHeight);
    const ImageDifference d = compareImages(image, *reference, kGoldenThreshold);
    EXPECT_LT(d.meanAbs, kGoldenMeanAbs) << "actual image: " << actualPath;
    EXPECT_LT(d.fractionOver, kGoldenFractionOver) << "actual image: " << actualPath;
    // The image is not blank: a real surface covers a good part of the frame.
    const ImageDifference background = compareImages(image, Image{kWidth, kHeight, std::vector<std::uint8_t>(kWidth * kHeight * 4, 23)}, 24);
    EXPECT_GT(background.fractionOver, 0.08);
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenTest,
                         ::testing::Values(GoldenCase{SurfaceKind::Sphere, ProgramKind::Tessellated}, GoldenCase{SurfaceKind::Sphere, ProgramKind::Pom},
                                           GoldenCase{SurfaceKind::Cylinder, ProgramKind::Tessellated}, GoldenCase{SurfaceKind::Cylinder, ProgramKind::Pom},
                                           GoldenCase{SurfaceKind::Torus, ProgramKind::Tessellated}, GoldenCase{SurfaceKind::Torus, ProgramKind::Pom},
                                           GoldenCase{SurfaceKind::Plane, ProgramKind::Tessellated}, GoldenCase{SurfaceKind::Plane, ProgramKind::Pom}),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) { return goldenName(param.param); });

// [SECTION] 5. Silhouettes
class SilhouetteTest : public RenderTest {};

Graph constantDisplacement(double h) {
    Graph g;
    GraphBuilder b(g);
    b.link(b.constant(h), "out", b.add("output"), "displacement");
    return g;
}

TEST_F(SilhouetteTest, TessellationChangesTheOutlineAndPomKeepsTheTopShells) {
    const Graph lumpy = loadPresetGraph(sourceDir() / "materials" / "lumpy.json");
    Scene scene = makeScene(lumpy, SurfaceKind::Sphere, maxTessLevel());
    RenderSettings& s = scene.settings;
    s.pomTessLevel = s.tessInner;  // same base tessellation, so outlines of equal shells match exactly
    const double hmax = scene.renderer->displacementBounds(s.surface, s.shape).height[1];  // POM's shell top
    ASSERT_GT(hmax, 0.05);
    const OrbitCamera camera = framedCamera(s, 30.0, 25.0);

    const auto tess = coverageMask(drawVariant(*scene.renderer, ProgramKind::Tessellated, s, camera, kWidth, kHeight));
    const auto pom = coverageMask(drawVariant(*scene.renderer, ProgramKind::Pom, s, camera, kWidth, kHeight));
    RenderSettings flat = s;
    flat.heightScale = 0.0;  // the undisplaced sphere
    const auto undisplaced = coverageMask(drawVariant(*scene.renderer, ProgramKind::Tessellated, flat, camera, kWidth, kHeight));

    // The top shell S + H·hmax·N (hmax the guaranteed bound), drawn by the tessellated program from a constant material.
    MaterialRenderer shellRenderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(shellRenderer.setGraph(constantDisplacement(hmax), diagnostics));
    const auto shell = coverageMask(drawVariant(shellRenderer, ProgramKind::Tessellated, s, camera, kWidth, kHeight));

    int covered = 0;
    for (bool b : tess) covered += b;
    ASSERT_GT(covered, kWidth * kHeight / 10);
    const int tessVsFlat = countDifferent(tess, undisplaced), tessVsShell = countDifferent(tess, shell);
    const int pomVsShell = countDifferent(pom, shell), pomVsFlat = countDifferent(pom, undisplaced);
    RecordProperty("tess_vs_undisplaced", tessVsFlat);
    RecordProperty("tess_vs_shell", tessVsShell);
    RecordProperty("pom_vs_shell", pomVsShell);
    // Tessellation moves the outline: a lumpy silhouette, neither the base sphere nor the top shell.
    EXPECT_GT(tessVsFlat, 150);
    EXPECT_GT(tessVsShell, 150);
    // POM draws the top shell and fakes the relief inside it: the outline is the shell's.
    EXPECT_LE(pomVsShell, 4);
    // (And it is not the base sphere's: the shell is lifted by hmax.)
    EXPECT_GT(pomVsFlat, 100);
}

// [SECTION] 6. Tessellation and POM agree head-on on the plane
// Tolerance head-on: mean |difference| per RGB channel over the pixels both variants cover below
// 1/255, and fewer than 1% of those pixels differ by more than 24/255 (POM marches a baked 64²
// height map while tessellation evaluates the graph per vertex; off-centre pixels see the plane up
// to ~20° off the normal). Measured on llvmpipe: 0.03/255 head-on, 0.27/255 at 20° elevation.
// At a grazing angle POM distorts: the mean difference must be over 3× the head-on one (+0.1).
class HeadOnTest : public RenderTest {};

TEST_F(HeadOnTest, PlaneVariantsAgreeHeadOnBetterThanAtAGrazingAngle) {
    Graph lumpy = greyLumpy();
    lumpy.settings.heightScale = 0.5;
    Scene scene = makeScene(lumpy, SurfaceKind::Plane, maxTessLevel());
    RenderSettings& s = scene.settings;
    s.normalSource = NormalSource::FiniteDifferences;  // both variants: differences of the graph
    s.pomMinSamples = 32;
    s.pomMaxSamples = 64;

    auto compare = [&](double elevation) {
        const OrbitCamera camera = framedCamera(s, 0.0, elevation);
        const Image tess = drawVariant(*scene.renderer, ProgramKind::Tessellated, s, camera, kWidth, kHeight);
        const Image pom = drawVariant(*scene.renderer, ProgramKind::Pom, s, camera, kWidth, kHeight);
        auto both = coverageMask(tess);
        const auto pomMask = coverageMask(pom);
        for (std::size_t i = 0; i < both.size(); ++i) both[i] = both[i] && pomMask[i];
        return compareImages(tess, pom, 24, &both);
    };
    const ImageDifference headOn = compare(90.0);
    const ImageDifference grazing = compare(20.0);
    RecordProperty("head_on_mean", std::to_string(headOn.meanAbs));
    RecordProperty("grazing_mean", std::to_string(grazing.meanAbs));
    ASSERT_GT(headOn.compared, kWidth * kHeight / 6);
    ASSERT_GT(grazing.compared, kWidth * kHeight / 20);
    EXPECT_LT(headOn.meanAbs, 1.0) << "grazing mean " << grazing.meanAbs;
    EXPECT_LT(headOn.fractionOver, 0.01);
    EXPECT_GT(grazing.meanAbs, 3.0 * headOn.meanAbs + 0.1) << "head-on " << headOn.meanAbs;
}

// POM's two height sources — the baked texture and the graph evaluated at every step — march the same
// relief: their images agree closely (mean < 2/255; the texture is a 256² bake, so texel-sized
// differences remain), while a march through a relief 4× deeper clearly differs (mean > 4/255), so
// the comparison can tell reliefs apart.
TEST_F(HeadOnTest, PomFromTheGraphAgreesWithPomFromTheBake) {
    Graph lumpy = loadPresetGraph(sourceDir() / "materials" / "lumpy.json");
    lumpy.settings.heightScale = 0.5;
    Scene scene = makeScene(lumpy, SurfaceKind::Plane, maxTessLevel());
    RenderSettings& s = scene.settings;
    s.normalSource = NormalSource::FiniteDifferences;
    Diagnostics diagnostics;
    ASSERT_TRUE(scene.renderer->bake(256, s, diagnostics));
    const OrbitCamera camera = framedCamera(s, 30.0, 45.0);
    s.pomHeightSource = PomHeightSource::BakedTexture;
    const Image baked = drawVariant(*scene.renderer, ProgramKind::Pom, s, camera, kWidth, kHeight);
    s.pomHeightSource = PomHeightSource::Graph;
    const Image graph = drawVariant(*scene.renderer, ProgramKind::Pom, s, camera, kWidth, kHeight);
    s.heightScale *= 4.0;
    const Image deeper = drawVariant(*scene.renderer, ProgramKind::Pom, s, camera, kWidth, kHeight);
    const auto mask = coverageMask(baked);
    const ImageDifference same = compareImages(baked, graph, 24, &mask);
    const ImageDifference other = compareImages(baked, deeper, 24, &mask);
    ASSERT_GT(same.compared, kWidth * kHeight / 6);
    EXPECT_LT(same.meanAbs, 2.0) << "deeper relief: " << other.meanAbs;
    EXPECT_GT(other.meanAbs, 4.0) << "same relief: " << same.meanAbs;
}

// Soft self-shadowing darkens POM where the relief blocks the light and nowhere brightens it: with a
// low light, the shadowed image has a lower mean and a clear share of pixels (> 2%) at least 8/255
// darker, and no pixel more than 2/255 brighter.
TEST_F(HeadOnTest, PomSoftShadowsOnlyDarken) {
    Graph lumpy = loadPresetGraph(sourceDir() / "materials" / "lumpy.json");
    lumpy.settings.heightScale = 0.5;
    Scene scene = makeScene(lumpy, SurfaceKind::Plane, maxTessLevel());
    RenderSettings& s = scene.settings;
    s.heightScale = 1.0;
    s.lightDirection = {1.0, 0.2, 0.15};
    const OrbitCamera camera = framedCamera(s, 20.0, 60.0);
    s.pomSoftShadows = false;
    const Image lit = drawVariant(*scene.renderer, ProgramKind::Pom, s, camera, kWidth, kHeight);
    s.pomSoftShadows = true;
    const Image shadowed = drawVariant(*scene.renderer, ProgramKind::Pom, s, camera, kWidth, kHeight);
    int darker = 0, brighter = 0, covered = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            if (lit.at(x, y, 3) == 0) continue;
            ++covered;
            const int d = int(shadowed.at(x, y, 0)) - int(lit.at(x, y, 0));
            darker += d <= -8;
            brighter += d > 2;
        }
    ASSERT_GT(covered, kWidth * kHeight / 6);
    EXPECT_GT(darker, covered / 50);
    EXPECT_EQ(brighter, 0);
}

// A frame of many instances split into several draws (RenderSettings::instancesPerDraw, which keeps
// each GPU submission short) draws exactly the image of one instanced draw, for both variants; and
// the instances really are spread out (one instance alone covers far fewer pixels).
TEST_F(HeadOnTest, InstancesSplitIntoSeveralDrawsDrawTheSameImage) {
    Graph lumpy = loadPresetGraph(sourceDir() / "materials" / "lumpy.json");
    Scene scene = makeScene(lumpy, SurfaceKind::Sphere, maxTessLevel());
    RenderSettings& s = scene.settings;
    s.instanceCount = 10;
    s.instanceSpacing = 3.0;
    OrbitCamera camera;
    camera.distance = 22.0;
    for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom}) {
        s.instancesPerDraw = 0;
        const Image one = drawVariant(*scene.renderer, kind, s, camera, kWidth, kHeight);
        s.instancesPerDraw = 3;  // draws of 3, 3, 3 and 1
        const Image split = drawVariant(*scene.renderer, kind, s, camera, kWidth, kHeight);
        s.instanceCount = 1;
        s.instancesPerDraw = 0;
        const Image single = drawVariant(*scene.renderer, kind, s, camera, kWidth, kHeight);
        s.instanceCount = 10;
        ASSERT_FALSE(one.rgba.empty());
        EXPECT_EQ(one.rgba, split.rgba) << "variant " << static_cast<int>(kind);
        const auto count = [](const std::vector<bool>& m) { return std::count(m.begin(), m.end(), true); };
        EXPECT_GT(count(coverageMask(one)), 5 * count(coverageMask(single))) << "variant " << static_cast<int>(kind);
    }
}

}  // namespace
}  // namespace relevo::render_test
