// The noise lookups (shaders/lib/noise_lookup_*.glsl) on the GPU: every variant gives the values of
// the original const-array noise bit for bit — relevo_noise and relevo_noiseGradient's value, at 10⁵+
// points including negative cells, |p| up to 10⁴ and cell boundaries — the analytic gradient matches
// the CPU's perlinNoiseGradient, and every program kind draws the same pixels with every variant.
#include <bit>
#include <cmath>
#include <cstring>
#include <random>

#include "app/gl/objects.h"
#include "app/gl/program.h"
#include "app/render/material_export.h"
#include "app/render/noise_tables.h"
#include "core/graph_builder.h"
#include "core/perlin.h"
#include "render_test_support.h"
#include "tests/support/files.h"

namespace relevo::render_test {
namespace {

// Points where the lookups and the wrap matter: random at three scales (to ±10⁴, where float32 still
// has a fractional part), exact integers and their float neighbours (cell boundaries, ±0, the 255/256
// wrap), each rounded to float so the CPU sees exactly what the GPU does.
std::vector<std::array<float, 3>> noisePoints() {
    std::vector<std::array<float, 3>> points;
    std::mt19937 rng(12);
    for (double scale : {4.0, 300.0, 1.0e4}) {
        std::uniform_real_distribution<double> d(-scale, scale);
        for (int i = 0; i < 30000; ++i)
            points.push_back({static_cast<float>(d(rng)), static_cast<float>(d(rng)), static_cast<float>(d(rng))});
    }
    std::uniform_int_distribution<int> cell(-600, 600), pick(0, 3);
    auto boundary = [&](int k) {
        const float f = static_cast<float>(k);
        switch (pick(rng)) {
            case 0: return f;
            case 1: return std::nextafter(f, -INFINITY);
            case 2: return std::nextafter(f, INFINITY);
            default: return k == 0 ? -0.0f : f + 0.5f;
        }
    };
    for (int i = 0; i < 20000; ++i) points.push_back({boundary(cell(rng)), boundary(cell(rng)), boundary(cell(rng))});
    for (int k : {-257, -256, -255, -1, 0, 1, 255, 256, 257, 9999, -9999})
        points.push_back({static_cast<float>(k), static_cast<float>(k), static_cast<float>(k)});
    return points;
}

class NoiseLookupTest : public RenderTest {
protected:
    // xyzw per point: x the value, yzw the gradient (zero when gradient is false).
    std::vector<float> run(NoiseLookup lookup, bool gradient, const std::vector<std::array<float, 3>>& points, bool bindTables = true) {
        std::string text = relevo::test::readBytes(testDir() / "shaders" / "noise_probe.comp");
        if (gradient) text.insert(text.find('\n') + 1, "#define RELEVO_PROBE_GRADIENT\n");
        const auto source = assembleStageText(text, lookup);
        EXPECT_TRUE(source) << source.error().message;
        if (!source) return {};
        gl::ProgramSources sources;
        sources.compute = *source;
        const gl::ProgramResult program = gl::compileProgram(sources);
        EXPECT_TRUE(program.ok()) << noiseLookupName(lookup) << ": " << program.errorText();
        if (!program.ok()) return {};
        std::vector<float> in(points.size() * 4, 0.0f);
        for (std::size_t i = 0; i < points.size(); ++i) std::memcpy(&in[4 * i], points[i].data(), 3 * sizeof(float));
        gl::Buffer input = gl::Buffer::create(), output = gl::Buffer::create();
        glNamedBufferStorage(input.id(), static_cast<GLsizeiptr>(in.size() * sizeof(float)), in.data(), 0);
        glNamedBufferStorage(output.id(), static_cast<GLsizeiptr>(in.size() * sizeof(float)), nullptr, GL_MAP_READ_BIT);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, input.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, output.id());
        if (bindTables) {
            tables->bind();
        } else {
            glBindTextureUnit(kNoiseTableUnit, 0);
            glBindTextureUnit(kNoisePermutationUnit, 0);
        }
        program.program->set("u_pointCount", static_cast<int>(points.size()));
        program.program->use();
        glDispatchCompute(static_cast<GLuint>((points.size() + 63) / 64), 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::vector<float> out(in.size());
        glGetNamedBufferSubData(output.id(), 0, static_cast<GLsizeiptr>(out.size() * sizeof(float)), out.data());
        glUseProgram(0);
        return out;
    }

    void SetUp() override {
        RenderTest::SetUp();
        tables = NoiseTables::create();  // needs the context SetUp made current
    }
    void TearDown() override {
        tables.reset();
        RenderTest::TearDown();
    }

    std::optional<NoiseTables> tables;
};

TEST(NoiseTableTexels, AreThePermutationComposedAsTheShaderReadsThem) {
    const auto& p = perlinPermutation();
    auto perm = [&](int i) { return p[static_cast<std::size_t>(i & 255)]; };
    const std::vector<std::uint8_t> t = noiseTableTexels();
    ASSERT_EQ(t.size(), std::size_t(kNoiseTableWidth) * kNoiseTableHeight * 4);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const std::size_t at = (std::size_t(y) * kNoiseTableWidth + x) * 4;
            const int a = perm(x) + y, b = perm(x + 1) + y;
            ASSERT_EQ(t[at], perm(a));
            ASSERT_EQ(t[at + 1], perm(a + 1));
            ASSERT_EQ(t[at + 2], perm(b));
            ASSERT_EQ(t[at + 3], perm(b + 1));
        }
    for (int i = 0; i < 256; ++i) {
        const std::size_t at = (256u * kNoiseTableWidth + std::size_t(i)) * 4;
        ASSERT_EQ(t[at], perm(i));
        ASSERT_EQ(t[at + 1], perm(i + 1));
    }
}

TEST_F(NoiseLookupTest, EveryVariantGivesTheConstArrayValuesBitForBitAndTheCpuGradient) {
    const auto points = noisePoints();
    ASSERT_GE(points.size(), 100000u);
    const std::vector<float> reference = run(NoiseLookup::ConstArray, false, points);
    ASSERT_EQ(reference.size(), points.size() * 4);
    for (NoiseLookup lookup : kNoiseLookups) {
        const std::string name(noiseLookupName(lookup));
        const std::vector<float> value = run(lookup, false, points), withGradient = run(lookup, true, points);
        ASSERT_EQ(value.size(), reference.size()) << name;
        ASSERT_EQ(withGradient.size(), reference.size()) << name;
        int valueMismatches = 0, gradientValueMismatches = 0, gradientErrors = 0, cpuValueErrors = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const std::uint32_t want = std::bit_cast<std::uint32_t>(reference[4 * i]);
            const auto& p = points[i];
            if (std::bit_cast<std::uint32_t>(value[4 * i]) != want && valueMismatches++ < 5)
                ADD_FAILURE() << name << ": relevo_noise(" << p[0] << ", " << p[1] << ", " << p[2] << ") = " << value[4 * i]
                              << ", const_array gives " << reference[4 * i];
            if (std::bit_cast<std::uint32_t>(withGradient[4 * i]) != want && gradientValueMismatches++ < 5)
                ADD_FAILURE() << name << ": relevo_noiseGradient's value at (" << p[0] << ", " << p[1] << ", " << p[2]
                              << ") = " << withGradient[4 * i] << ", relevo_noise gives " << reference[4 * i];
            const double cpuValue = perlinNoise(p[0], p[1], p[2]);
            if (!(std::abs(value[4 * i] - cpuValue) <= 1e-5) && cpuValueErrors++ < 5)
                ADD_FAILURE() << name << ": noise " << value[4 * i] << " vs the CPU's " << cpuValue;
            const std::array<double, 3> cpu = perlinNoiseGradient(p[0], p[1], p[2]);
            for (std::size_t c = 0; c < 3; ++c) {
                const double gpu = withGradient[4 * i + 1 + c];
                if (!(std::abs(gpu - cpu[c]) <= 1e-4 + 1e-4 * std::abs(cpu[c])) && gradientErrors++ < 5)
                    ADD_FAILURE() << name << ": gradient[" << c << "] at (" << p[0] << ", " << p[1] << ", " << p[2] << ") = " << gpu
                                  << ", the CPU's perlinNoiseGradient gives " << cpu[c];
            }
        }
        EXPECT_EQ(valueMismatches, 0) << name;
        EXPECT_EQ(gradientValueMismatches, 0) << name;
        EXPECT_EQ(gradientErrors, 0) << name;
        EXPECT_EQ(cpuValueErrors, 0) << name;
    }
    // The control: without its table a texture variant reads zeros, and the comparison sees it.
    const std::vector<float> unbound = run(NoiseLookup::Texture2D, false, points, false);
    ASSERT_EQ(unbound.size(), reference.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
        differing += std::bit_cast<std::uint32_t>(unbound[4 * i]) != std::bit_cast<std::uint32_t>(reference[4 * i]);
    EXPECT_GT(differing, points.size() / 2);
}

// The renderer binds the tables for every program it draws with: bake, tessellated, POM and GPU
// evaluation give the const-array results exactly with every variant.
TEST_F(NoiseLookupTest, EveryProgramKindGivesTheSameResultsWithEveryVariant) {
    const Graph graph = loadPresetGraph(sourceDir() / "materials" / "ridge.json");
    RenderSettings settings;
    const OrbitCamera camera = defaultExportCamera(settings);
    const std::vector<SurfacePoint> points = randomPoints(4096, 3.0, 5);
    struct Results {
        std::vector<float> baked;
        Image tess, pom;
        std::vector<std::array<double, 3>> evaluated;
    };
    auto resultsWith = [&](NoiseLookup lookup) {
        MaterialRenderer renderer(nullptr, "", maxTessLevel());
        renderer.setNoiseLookup(lookup);
        Diagnostics d;
        Results r;
        EXPECT_TRUE(renderer.setGraph(graph, d));
        if (auto maps = renderer.bake(64, settings, d)) r.baked = maps->heightNormal;
        r.tess = drawVariant(renderer, ProgramKind::Tessellated, settings, camera, 96, 72);
        r.pom = drawVariant(renderer, ProgramKind::Pom, settings, camera, 96, 72);
        if (auto values = renderer.evaluate(points, std::nullopt, d)) r.evaluated = *values;
        EXPECT_TRUE(d.empty()) << noiseLookupName(lookup) << ": " << (d.empty() ? "" : d.front().message);
        return r;
    };
    const Results reference = resultsWith(NoiseLookup::ConstArray);
    ASSERT_EQ(reference.baked.size(), 64u * 64u * 4u);
    ASSERT_EQ(reference.evaluated.size(), points.size());
    for (NoiseLookup lookup : kNoiseLookups) {
        const Results r = resultsWith(lookup);
        const std::string name(noiseLookupName(lookup));
        EXPECT_TRUE(r.baked == reference.baked) << name << ": bake";
        EXPECT_TRUE(r.tess.rgba == reference.tess.rgba) << name << ": tessellated";
        EXPECT_TRUE(r.pom.rgba == reference.pom.rgba) << name << ": pom";
        EXPECT_TRUE(r.evaluated == reference.evaluated) << name << ": GPU evaluation";
    }
}

// The noise bases' lattice hashes (lib/lattice_hash_<variant>.glsl) give the same integers with every
// lookup: value noise, simplex, Voronoi and a Voronoi-basis fractal evaluate bit for bit alike.
TEST_F(NoiseLookupTest, NoiseBasesGiveTheSameValuesWithEveryVariant) {
    Graph graph;
    GraphBuilder b(graph);
    const char* types[] = {"value_noise", "simplex", "simplex_2d", "voronoi", "voronoi_2d", "fractal"};
    NodeId sum = -1;
    for (const char* type : types) {
        const NodeId n = b.add(type);
        if (std::string(type) == "fractal") b.set(n, "basis", ParamValue::makeEnum(2));
        const std::string pin = findNodeDef(type)->outputs[0].name;
        if (sum < 0) {
            sum = n;
            continue;
        }
        const NodeId add = b.add("add");
        b.link(sum, "out", add, "a").link(n, pin, add, "b");
        sum = add;
    }
    b.link(sum, "out", b.add("output"), "displacement");
    const std::vector<SurfacePoint> points = randomPoints(4096, 3.0, 11);
    auto evaluated = [&](NoiseLookup lookup) {
        MaterialRenderer renderer(nullptr, "", maxTessLevel());
        renderer.setNoiseLookup(lookup);
        Diagnostics d;
        EXPECT_TRUE(renderer.setGraph(graph, d));
        std::vector<std::array<double, 3>> values;
        if (auto v = renderer.evaluate(points, std::nullopt, d)) values = *v;
        EXPECT_TRUE(d.empty()) << noiseLookupName(lookup) << ": " << (d.empty() ? "" : d.front().message);
        return values;
    };
    const auto reference = evaluated(NoiseLookup::ConstArray);
    ASSERT_EQ(reference.size(), points.size());
    for (NoiseLookup lookup : kNoiseLookups) EXPECT_TRUE(evaluated(lookup) == reference) << noiseLookupName(lookup);
}

}  // namespace
}  // namespace relevo::render_test
