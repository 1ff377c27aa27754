// The float32 precision estimate (core/float_precision.h) and its validation warnings, without a GPU;
// tests/render/float_precision_gpu_test.cpp checks the estimate against llvmpipe.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/float_precision.h"
#include "core/graph_builder.h"
#include "core/preset.h"
#include "core/validate.h"

namespace relevo {
namespace {

// Copies, so a temporary ValidatedGraph may be asked.
Diagnostics warningsOf(const ValidatedGraph& v, NodeId node) {
    Diagnostics out;
    for (const Diagnostic& d : v.diagnostics)
        if (d.severity == Severity::Warning && d.nodeId == node) out.push_back(d);
    return out;
}

Graph fbmGraph(double frequency, int octaves, double lacunarity, NodeId& fbm) {
    Graph g;
    GraphBuilder b(g);
    fbm = b.add("fbm");
    b.set(fbm, "frequency", ParamValue::makeFloat(frequency));
    b.set(fbm, "octaves", ParamValue::makeInt(octaves));
    b.set(fbm, "lacunarity", ParamValue::makeFloat(lacunarity));
    b.link(fbm, "out", b.add("output"), "displacement");
    return g;
}

TEST(FloatPrecision, UlpIsTheSpacingOfFloat32) {
    EXPECT_EQ(float32Ulp(1.0), std::ldexp(1.0, -23));
    EXPECT_EQ(float32Ulp(1.999), std::ldexp(1.0, -23));
    EXPECT_EQ(float32Ulp(2.0), std::ldexp(1.0, -22));
    EXPECT_EQ(float32Ulp(-600.0), std::ldexp(1.0, 9 - 23));
    EXPECT_EQ(float32Ulp(0.0), std::ldexp(1.0, -149));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> exponent(-100.0, 100.0);
    for (int i = 0; i < 1000; ++i) {
        const float x = static_cast<float>(std::exp2(exponent(rng)));
        EXPECT_EQ(float32Ulp(x), double(std::nextafter(x, INFINITY)) - double(x)) << x;
    }
}

TEST(FloatPrecision, ErrorGrowsWithFrequencyAndOctaves) {
    const FractalParams base{1.0, 1.0, 4, 2.0, 0.5};
    for (FractalKind kind : {FractalKind::Fbm, FractalKind::Turbulence, FractalKind::Ridged}) {
        double previous = 0.0;
        for (int n = 1; n <= 16; ++n) {
            FractalParams f = base;
            f.octaves = n;
            const double e = fractalFloatError(kind, 1.0, f);
            EXPECT_GT(e, previous) << n;
            previous = e;
        }
        // Doubling the frequency doubles every octave's argument: one binade more, twice the ulp.
        FractalParams f = base, twice = base;
        twice.frequency = 2.0;
        EXPECT_NEAR(fractalFloatError(kind, 1.0, twice) / fractalFloatError(kind, 1.0, f), 2.0, 0.2);
    }
    EXPECT_LT(noiseFloatError(1.0, 1.0, 1.0, 0.0), noiseFloatError(1.0, 1000.0, 1.0, 0.0));
    EXPECT_LT(noiseFloatError(1.0, 1.0, 1.0, 0.0), noiseFloatError(1.0, 1.0, 1.0, 1000.0));
    EXPECT_LT(stripesFloatError(1.0, 1.0), stripesFloatError(1.0, 1000.0));
    EXPECT_LT(sinFloatError(1.0), sinFloatError(1e4));
    // The numbers: 16 octaves of lacunarity 8 on the unit sphere are hopeless (noise's full
    // swing); fbm of lacunarity 6.16 at |p| ≈ 600 is far beyond 1e-3.
    EXPECT_GT(fractalFloatError(FractalKind::Fbm, 1.0, {1.0, 1.0, 16, 8.0, 0.5}), 8 * kGpuResultTolerance);
    EXPECT_GT(fractalFloatError(FractalKind::Fbm, 600.0, {1.0, 1.0, 4, 6.16, 0.5}), 4 * kGpuResultTolerance);
}

TEST(FloatPrecision, DefaultsAreSafe) {
    EXPECT_LE(fractalFloatError(FractalKind::Fbm, 1.0, {1.0, 1.0, 4, 2.0, 0.5}), 1e-5);
    EXPECT_LE(noiseFloatError(1.0, 1.0, 1.0, 0.0), 1e-6);
    EXPECT_LE(stripesFloatError(1.0, 1.0), 1e-5);
    EXPECT_LE(sinFloatError(10.0), 1e-5);
    for (const Graph& g : {thesisLumpy(), thesisMarble(), thesisRidge()}) EXPECT_TRUE(validate(g).diagnostics.empty());
}

TEST(FloatPrecision, WarningNamesTheNodeAndASafeOctaveCount) {
    NodeId fbm = -1;
    const Graph g = fbmGraph(1.0, 16, 8.0, fbm);
    const ValidatedGraph v = validate(g);
    EXPECT_TRUE(v.ok) << "a warning, not an error";
    const auto warnings = warningsOf(v, fbm);
    ASSERT_EQ(warnings.size(), 1u);
    const std::string& m = warnings[0].message;
    EXPECT_NE(m.find("fbm node " + std::to_string(fbm)), std::string::npos) << m;
    EXPECT_NE(m.find("octave 16"), std::string::npos) << m;
    EXPECT_EQ(warnings[0].pointer, "/nodes/0");
    // The advice holds: the octave count it names gives no warning, one more does.
    const auto at = m.find("use at most ");
    ASSERT_NE(at, std::string::npos) << m;
    const int safe = std::stoi(m.substr(at + 12));
    EXPECT_GE(safe, 1);
    EXPECT_LT(safe, 16);
    NodeId id = -1;
    EXPECT_TRUE(warningsOf(validate(fbmGraph(1.0, safe, 8.0, id)), id).empty()) << m;
    EXPECT_EQ(warningsOf(validate(fbmGraph(1.0, safe + 1, 8.0, id)), id).size(), 1u) << m;
}

TEST(FloatPrecision, SuggestedFrequencyIsSafe) {
    NodeId fbm = -1;
    const Graph g = fbmGraph(1000.0, 9, 4.0, fbm);
    const auto warnings = warningsOf(validate(g), fbm);
    ASSERT_EQ(warnings.size(), 1u);
    const std::string& m = warnings[0].message;
    const auto at = m.find("frequency ≤ ");
    ASSERT_NE(at, std::string::npos) << m;
    const double safe = std::stod(m.substr(at + std::string("frequency ≤ ").size()));
    EXPECT_GT(safe, 0.0);
    EXPECT_LT(safe * 2.5, 1000.0);
    NodeId id = -1;
    EXPECT_TRUE(warningsOf(validate(fbmGraph(safe, 9, 4.0, id)), id).empty()) << m;
    EXPECT_FALSE(warningsOf(validate(fbmGraph(safe * 2.5, 9, 4.0, id)), id).empty()) << m;
}

// The input's bounds decide: the same node warns behind a large scale and not without it, and
// says nothing where its input is unbounded (an image, read with no loader here).
TEST(FloatPrecision, InputBoundsDecide) {
    for (double scale : {1.0, 1e4}) {
        Graph g;
        GraphBuilder b(g);
        const NodeId transform = b.add("transform");
        b.set(transform, "scale", ParamValue::makeVec3(scale, scale, scale));
        const NodeId noise = b.add("noise");
        b.link(transform, "out", noise, "p").link(noise, "out", b.add("output"), "displacement");
        EXPECT_EQ(warningsOf(validate(g), noise).size(), scale > 1.0 ? 1u : 0u) << scale;
    }
    Graph g;
    GraphBuilder b(g);
    const NodeId image = b.add("image_height");
    b.set(image, "path", ParamValue::makeString("x.png"));
    const NodeId sine = b.add("sin");
    b.link(image, "out", sine, "x").link(sine, "out", b.add("output"), "displacement");
    EXPECT_TRUE(warningsOf(validate(g), sine).empty());
}

TEST(FloatPrecision, StripesAndSinWarn) {
    Graph g;
    GraphBuilder b(g);
    const NodeId split = b.add("split");
    b.link(b.add("position"), "out", split, "v");
    const NodeId stripes = b.add("stripes");
    b.set(stripes, "frequency", ParamValue::makeFloat(1000.0));
    const NodeId wide = b.add("multiply");  // x up to 8: the argument reaches 2π · 8000
    b.link(split, "x", wide, "a").link(b.constant(8.0), "out", wide, "b").link(wide, "out", stripes, "x");
    const NodeId scale = b.add("multiply");
    const NodeId sine = b.add("sin");
    b.link(split, "y", scale, "a").link(b.constant(1e5), "out", scale, "b");
    b.link(scale, "out", sine, "x");
    const NodeId sum = b.add("add");
    b.link(stripes, "out", sum, "a").link(sine, "out", sum, "b").link(sum, "out", b.add("output"), "displacement");
    const ValidatedGraph v = validate(g);
    ASSERT_TRUE(v.ok);
    ASSERT_EQ(warningsOf(v, stripes).size(), 1u);
    EXPECT_NE(warningsOf(v, stripes)[0].message.find("use frequency ≤"), std::string::npos);
    ASSERT_EQ(warningsOf(v, sine).size(), 1u);
    EXPECT_NE(warningsOf(v, sine)[0].message.find("keep |x| ≤"), std::string::npos);
}

// Issue #12 item 7, part 3: no shipped material gets a false warning.
TEST(FloatPrecision, ShippedPresetsGiveNoWarning) {
    int presets = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(RELEVO_SOURCE_DIR) / "materials")) {
        if (entry.path().extension() != ".json") continue;
        const PresetLoad load = loadPresetFile(entry.path().string());
        ASSERT_TRUE(load.preset) << entry.path();
        ++presets;
        for (const Diagnostic& d : validate(load.preset->graph).diagnostics)
            ADD_FAILURE() << entry.path().filename() << ": " << formatDiagnostic(d);
    }
    EXPECT_GE(presets, 8);
}

}  // namespace
}  // namespace relevo
