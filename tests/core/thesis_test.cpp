// The thesis's Listing 6, transcribed line by line, against the same functions built from nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/graph_builder.h"
#include "core/perlin.h"
#include "core/preset.h"
#include "test_support.h"

namespace relevo {
namespace {

// [SECTION] Listing 6, in double precision (PI as in the thesis's GLSL, but exact).
constexpr double PI = 3.14159265358979323846;
double noise(double x, double y, double z) { return perlinNoise(x, y, z); }
double turbulence(double x, double y, double z) {
    double t = -0.5;
    const double i = 128.0 / 12.0;
    for (double f = 1.0; f <= i; f *= 2) t += std::abs(noise(f * x, f * y, f * z) / f);
    return t;
}
double stripes(double x, double f) {
    const double t = 0.5 + 0.5 * std::sin(f * x * 2 * PI);
    return t * t - 0.5;
}
double marble(double x, double y, double z) { return 0.04 * stripes(x + 2 * turbulence(x, y, z), 1.6); }
double lumpy(double x, double y, double z) { return 0.2 * noise(2.0 * x, 2.0 * y, 2.0 * z); }
double ridgeoff(double h, double offset) {
    h = std::abs(h);
    h = offset - h;
    h = h * h;
    return h;
}
double ridgedmf(double x, double y, double z, int octaves) {
    const double lacunarity = 2.0, gain = 0.5, offset = 1.0;
    double sum = 0.0, freq = 2.0, amp = 0.5, prev = 1.0;
    for (int i = 0; i < octaves; i++) {
        const double n = ridgeoff(noise(x * freq, y * freq, z * freq), offset);
        sum += n * amp * prev;
        prev = n;
        freq *= lacunarity;
        amp *= gain;
    }
    return sum;
}
double ridge(double x, double y, double z) { return ridgedmf(x, y, z, 8); }

void expectMatches(const Graph& graph, double (*reference)(double, double, double)) {
    const Evaluator e = test::evaluatorFor(graph);
    for (const SurfacePoint& p : test::randomPoints(3000, 20.0)) {
        const double expected = reference(p.position[0], p.position[1], p.position[2]);
        ASSERT_NEAR(e.evaluate(p).displacement, expected, 1e-12)
            << "at " << p.position[0] << ", " << p.position[1] << ", " << p.position[2];
    }
}

TEST(Thesis, LumpyFromNodesEqualsListing6) { expectMatches(thesisLumpy(), lumpy); }
TEST(Thesis, MarbleFromNodesEqualsListing6) { expectMatches(thesisMarble(), marble); }
TEST(Thesis, RidgeFromNodesEqualsListing6) { expectMatches(thesisRidge(), ridge); }

TEST(Thesis, ShippedPresetsAreTheThesisFunctions) {
    struct Case {
        const char* file;
        double (*reference)(double, double, double);
    } cases[] = {{"materials/lumpy.json", lumpy}, {"materials/marble.json", marble}, {"materials/ridge.json", ridge},
                 {"materials/perlin.json", noise}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        PresetLoad load = loadPresetFile(test::sourcePath(c.file));
        ASSERT_TRUE(load.preset.has_value());
        expectMatches(load.preset->graph, c.reference);
    }
}

TEST(Thesis, MarbleIsNotTrivial) {
    // Guards the comparison above against two functions that are both (nearly) constant.
    const Evaluator e = test::evaluatorFor(thesisMarble());
    double lo = 1, hi = -1;
    for (const SurfacePoint& p : test::randomPoints(500, 3.0)) {
        lo = std::min(lo, e.evaluate(p).displacement);
        hi = std::max(hi, e.evaluate(p).displacement);
    }
    EXPECT_LT(lo, -0.015);
    EXPECT_GT(hi, 0.005);
}

}  // namespace
}  // namespace relevo
