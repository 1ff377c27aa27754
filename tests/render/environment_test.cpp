// Environment lighting (shaders/lib/environment.glsl, core/environment_map.h) on the GPU: off (or at
// strength 0) it changes no pixel of any program or path; on, its diffuse part is the CPU's
// irradiance per channel in the right directions, its specular part reflects the map the right way
// up, a coloured map tints the unlit side, the interpreter draws what the generated programs draw;
// and `relevo render --environment` reads maps and names the files it cannot use.
#include <fstream>
#include <functional>
#include <numbers>

#include "core/environment_map.h"
#include "core/graph_builder.h"
#include "render_test_support.h"
#include "test_meshes.h"
#include "tests/support/files.h"

namespace relevo::render_test {
namespace {

// A map of radiance(direction of each texel's centre), projected as loadEnvironmentMap does.
std::shared_ptr<const EnvironmentMap> mapOf(int w, int h, const std::function<std::array<double, 3>(const std::array<double, 3>&)>& radiance) {
    auto map = std::make_shared<EnvironmentMap>();
    map->path = "test";
    map->pixels = ImagePixels{w, h, 3, {}};
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (double c : radiance(equirectDirection((i + 0.5) / w, (j + 0.5) / h))) map->pixels.data.push_back(static_cast<float>(c));
    map->radiance = projectRadiance(map->pixels);
    return map;
}

Graph flatSphere() {
    Graph g;
    GraphBuilder b(g);
    const NodeId zero = b.add("constant");  // displacement 0; the output's base colour stays 0.8 grey
    b.set(zero, "value", ParamValue::makeFloat(0.0));
    b.link(zero, "out", b.add("output"), "displacement");
    return g;
}

TEST_F(RenderTest, EnvironmentOffOrAtStrengthZeroChangesNoPixel) {
    const Graph graph = loadPresetGraph(sourceDir() / "materials" / "lumpy.json");
    for (EvaluationPath path : {EvaluationPath::Specialised, EvaluationPath::Interpreted}) {
        FakeImageLoader images;
        MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
        renderer.setEvaluationPath(path);
        Diagnostics d;
        ASSERT_TRUE(renderer.setGraph(graph, d));
        ASSERT_TRUE(renderer.setMesh(std::make_shared<const TriangleMesh>(uvSphereMesh(12, 24))));
        RenderSettings settings = renderSettingsFor(graph.settings);
        auto maps = renderer.bake(64, settings, d);
        ASSERT_TRUE(maps);
        settings.heightRange = {maps->hmin, maps->hmax};
        const OrbitCamera camera = cameraAt(200, -20, 4.0);  // mostly the side the light does not reach
        for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Mesh}) {
            const Image plain = drawVariant(renderer, kind, settings, camera, 80, 60);
            const auto map = mapOf(32, 16, [](const auto& dir) { return std::array<double, 3>{2.0, 1.0 + dir[2], 0.5}; });
            ASSERT_TRUE(renderer.setEnvironment(map));
            RenderSettings off = settings;
            off.environment = environmentLighting(*map, 1.0);
            off.environment.enabled = false;  // coefficients set, the switch off
            RenderSettings zero = settings;
            zero.environment = environmentLighting(*map, 0.0);
            RenderSettings on = settings;
            on.environment = environmentLighting(*map, 1.0);
            const Image withOff = drawVariant(renderer, kind, off, camera, 80, 60);
            const Image withZero = drawVariant(renderer, kind, zero, camera, 80, 60);
            const Image withOn = drawVariant(renderer, kind, on, camera, 80, 60);
            ASSERT_TRUE(renderer.setEnvironment(nullptr));
            const std::string what = std::string(programName(kind)) + ", " + std::string(evaluationPathName(path));
            EXPECT_TRUE(plain.rgba == withOff.rgba) << what;
            EXPECT_TRUE(plain.rgba == withZero.rgba) << what;
            EXPECT_GT(compareImages(plain, withOn, 8).fractionOver, 0.1) << what << ": the environment changed nothing";
        }
    }
}

// With the directional light behind the sphere and no specular, a pixel shows 0.8 · E(n)/π: the
// CPU's irradiance of the map at the pixel's normal. The map's three channels grow along +x, +y and
// +z, so each view's brightest channel says the GPU reads the coefficients in the CPU's directions;
// turned by 90°, the map's +x light shows along +y.
TEST_F(RenderTest, EnvironmentDiffuseIsTheCpuIrradianceInEachDirection) {
    FakeImageLoader images;
    MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
    Diagnostics d;
    ASSERT_TRUE(renderer.setGraph(flatSphere(), d));
    const auto map = mapOf(64, 32, [](const auto& dir) {
        return std::array<double, 3>{0.5 * (1.0 + 0.6 * dir[0]), 0.5 * (1.0 + 0.6 * dir[1]), 0.5 * (1.0 + 0.6 * dir[2])};
    });
    ASSERT_TRUE(renderer.setEnvironment(map));
    RenderSettings settings;
    settings.ambient = 0.0;
    settings.specular = 0.0;
    settings.environment = environmentLighting(*map, 1.0);
    struct View {
        double azimuth, elevation;
        std::array<double, 3> normal;  // the normal at the sphere's centre pixel: towards the eye
        double rotation = 0.0;         // the map's turn about z; then the map's +x shows along +y
        std::array<double, 3> inMap = normal;  // that normal in the map's frame
    };
    for (const View& v : {View{0, 0, {1, 0, 0}}, View{90, 0, {0, 1, 0}}, View{180, 0, {-1, 0, 0}}, View{0, 89, {0, 0, 1}},
                          View{90, 0, {0, 1, 0}, 90.0, {1, 0, 0}}}) {
        settings.environment.rotationDegrees = v.rotation;
        settings.lightDirection = {-v.normal[0], -v.normal[1], -v.normal[2]};  // the seen side is unlit
        const Image image = drawVariant(renderer, ProgramKind::Tessellated, settings, cameraAt(v.azimuth, v.elevation, 4.0), 65, 65);
        ASSERT_EQ(image.width, 65);
        const std::array<double, 3> e = irradiance(map->radiance, v.inMap);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(image.at(32, 32, c), 255.0 * 0.8 * e[static_cast<std::size_t>(c)] / std::numbers::pi, 3.0)
                << "view az " << v.azimuth << " el " << v.elevation << ", map turned " << v.rotation << ", channel " << c;
    }
}

// A sky bright above and dark below, seen from the side: the specular part (the only difference
// between specular 1 and 0 here) is bright on the upper half, which reflects the sky, and dark on
// the lower, which reflects the ground; a map read upside down swaps them.
TEST_F(RenderTest, EnvironmentReflectionsShowTheSkyAboveAndTheGroundBelow) {
    FakeImageLoader images;
    MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
    Diagnostics d;
    ASSERT_TRUE(renderer.setGraph(flatSphere(), d));
    const auto map = mapOf(64, 32, [](const auto& dir) {
        const double l = dir[2] > 0.0 ? 1.0 : 0.0;
        return std::array<double, 3>{l, l, l};
    });
    ASSERT_TRUE(renderer.setEnvironment(map));
    RenderSettings settings;
    settings.lightDirection = {-1, 0, 0};  // behind the sphere
    settings.ambient = 0.0;
    settings.environment = environmentLighting(*map, 0.5);
    RenderSettings matte = settings;
    matte.specular = 0.0;
    settings.specular = 1.0;
    const OrbitCamera camera = cameraAt(0, 0, 4.0);
    const Image shiny = drawVariant(renderer, ProgramKind::Tessellated, settings, camera, 64, 64);
    const Image flat = drawVariant(renderer, ProgramKind::Tessellated, matte, camera, 64, 64);
    double upper = 0, lower = 0;  // image rows are top row first
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const double reflected = double(shiny.at(x, y, 0)) - double(flat.at(x, y, 0));
            if (y < 28) upper += reflected;
            else if (y > 36) lower += reflected;
        }
    EXPECT_GT(upper, 50.0 * 255.0) << "no sky in the upper half's reflections";
    EXPECT_LT(lower, 0.1 * upper) << "the lower half reflects the sky";
}

// A red environment reddens the side the light does not reach and leaves green and blue as they
// were; the interpreter's pixels are the generated programs' there too.
TEST_F(RenderTest, ARedEnvironmentTintsTheUnlitSideOnBothPaths) {
    const Graph graph = loadPresetGraph(sourceDir() / "materials" / "marble.json");
    const auto map = mapOf(32, 16, [](const auto&) { return std::array<double, 3>{0.6, 0.0, 0.0}; });
    std::array<Image, 2> lit, plain;
    for (int p = 0; p < 2; ++p) {
        FakeImageLoader images;
        MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
        renderer.setEvaluationPath(p ? EvaluationPath::Interpreted : EvaluationPath::Specialised);
        Diagnostics d;
        ASSERT_TRUE(renderer.setGraph(graph, d));
        ASSERT_TRUE(renderer.setEnvironment(map));
        RenderSettings settings = renderSettingsFor(graph.settings);
        settings.lightDirection = {-1, 0, 0};
        const OrbitCamera camera = cameraAt(0, 0, 4.0);
        plain[p] = drawVariant(renderer, ProgramKind::Tessellated, settings, camera, 64, 48);
        settings.environment = environmentLighting(*map, 1.0);
        lit[p] = drawVariant(renderer, ProgramKind::Tessellated, settings, camera, 64, 48);
    }
    const std::vector<bool> covered = coverageMask(plain[0]);
    double redGain = 0, otherChange = 0;
    int n = 0;
    for (std::size_t i = 0; i < covered.size(); ++i) {
        if (!covered[i]) continue;
        ++n;
        redGain += double(lit[0].rgba[4 * i]) - plain[0].rgba[4 * i];
        otherChange += std::abs(double(lit[0].rgba[4 * i + 1]) - plain[0].rgba[4 * i + 1]) + std::abs(double(lit[0].rgba[4 * i + 2]) - plain[0].rgba[4 * i + 2]);
    }
    ASSERT_GT(n, 500);
    EXPECT_GT(redGain / n, 60.0) << "the red environment hardly reddens the unlit side";
    EXPECT_EQ(otherChange, 0.0) << "a map without green or blue changed them";
    const ImageDifference paths = compareImages(lit[0], lit[1], 1);
    EXPECT_EQ(paths.fractionOver, 0.0) << "interpreted and generated pixels differ by more than 1/255";
}

int relevo(const std::string& arguments, std::string& output) { return runCommand(shellQuote(RELEVO_BINARY) + " " + arguments, output); }

TEST(CliEnvironment, RenderReadsTheShippedDefaultAndOtherMaps) {
    const auto dir = freshTempDir("cli_environment");
    const std::string marble = shellQuote((sourceDir() / "materials" / "marble.json").string());
    std::string out;
    ASSERT_EQ(relevo("render " + marble + " --variant tess --size 96x72 --bake-size 32 -o " + shellQuote((dir / "plain.png").string()), out), 0) << out;
    ASSERT_EQ(relevo("render " + marble + " --variant tess --size 96x72 --bake-size 32 --environment default -o " +
                         shellQuote((dir / "lit.png").string()), out), 0) << out;
    ASSERT_EQ(relevo("render " + marble + " --variant tess --size 96x72 --bake-size 32 --environment " +
                         shellQuote((sourceDir() / "materials" / "environments" / "default.hdr").string()) +
                         " --environment-strength 0 -o " + shellQuote((dir / "zero.png").string()), out), 0) << out;
    ASSERT_EQ(relevo("render " + marble + " --variant tess --size 96x72 --bake-size 32 --environment default --environment-rotation 180 -o " +
                         shellQuote((dir / "turned.png").string()), out), 0) << out;
    std::string error;
    const auto plain = readPng(dir / "plain.png", error), lit = readPng(dir / "lit.png", error), zero = readPng(dir / "zero.png", error);
    const auto turned = readPng(dir / "turned.png", error);
    ASSERT_TRUE(plain && lit && zero && turned) << error;
    EXPECT_GT(compareImages(*plain, *lit, 8).fractionOver, 0.1) << "the default environment changed nothing";
    EXPECT_GT(compareImages(*lit, *turned, 2).fractionOver, 0.01) << "turning the map (its sun) changed nothing";
    EXPECT_TRUE(plain->rgba == zero->rgba) << "strength 0 changed pixels";
}

TEST(CliEnvironment, AnUnusableMapIsAnErrorNamingTheFile) {
    const auto dir = freshTempDir("cli_environment_bad");
    const std::string marble = shellQuote((sourceDir() / "materials" / "marble.json").string());
    std::ofstream(dir / "notes.hdr") << "this is not a Radiance file\n";
    std::ofstream(dir / "sky.txt") << "text\n";
    for (const std::string name : {"missing.hdr", "notes.hdr", "sky.txt"}) {
        const std::string file = (dir / name).string();
        std::string out;
        EXPECT_EQ(relevo("render " + marble + " --variant tess --size 32x24 --bake-size 16 --environment " + shellQuote(file) + " -o " +
                             shellQuote((dir / "out.png").string()), out), 1) << out;
        EXPECT_NE(out.find("environment map"), std::string::npos) << out;
        EXPECT_NE(out.find(file), std::string::npos) << out;
        EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
    }
    std::string out;
    EXPECT_NE(relevo("render " + marble + " --environment-strength 2 -o " + shellQuote((dir / "out.png").string()), out), 0) << out;
}

}  // namespace
}  // namespace relevo::render_test
