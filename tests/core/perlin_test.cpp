// Perlin noise against the reference implementation's values, and its analytic gradient.
#include <gtest/gtest.h>

#include <cmath>

#include "core/perlin.h"

namespace relevo {
namespace {

TEST(Perlin, ReferenceValue) { EXPECT_NEAR(perlinNoise(3.14, 42, 7), 0.13691995878400012, 1e-15); }

TEST(Perlin, ZeroAtLatticePoints) {
    // At integer points every corner vector is zero, so the reference implementation returns 0.
    for (int x = -3; x <= 3; ++x)
        for (int y = -2; y <= 2; ++y) EXPECT_EQ(perlinNoise(x, y, 5), 0.0);
}

TEST(Perlin, HandComputedCornerCase) {
    // At (0.5, 0, 0): v = w = 0 and u = fade(0.5) = 0.5, so noise = ½·grad(p[AA], ½,0,0) + ½·grad(p[BA], −½,0,0)
    // with AA = p[p[0]] = p[151] = 42 → p[42] = 10 (h = 10: u = y, v = z → 0) and
    // BA = p[p[1]] = p[160] = 145... both gradients read y and z, which are 0.
    EXPECT_EQ(perlinNoise(0.5, 0, 0), 0.0);
    // Periodic with period 256 in each axis.
    EXPECT_NEAR(perlinNoise(3.14 + 256, 42, 7), perlinNoise(3.14, 42, 7), 1e-12);
    EXPECT_NEAR(perlinNoise(3.14, 42 - 256, 7), perlinNoise(3.14, 42, 7), 1e-12);
}

TEST(Perlin, NegativeCoordinatesWrapLikeJava) {
    // Java's (int)Math.floor(x) & 255 wraps negatives into [0, 255]: noise(x − 256) == noise(x).
    EXPECT_NEAR(perlinNoise(-3.14, -42.5, -7.25), perlinNoise(-3.14 + 256, -42.5 + 512, -7.25 + 256), 1e-12);
}

TEST(Perlin, BoundedAndNotConstant) {
    double lo = 1, hi = -1;
    for (int i = 0; i < 2000; ++i) {
        const double v = perlinNoise(i * 0.173, i * 0.311, i * 0.0571);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    EXPECT_GE(lo, -1.0);
    EXPECT_LE(hi, 1.0);
    EXPECT_LT(lo, -0.3);
    EXPECT_GT(hi, 0.3);
}

TEST(Perlin, GradientMatchesCentralDifferences) {
    const double h = 1e-6;
    for (int i = 0; i < 200; ++i) {
        const double x = 0.37 * i - 11.3, y = 0.123 * i + 2.1, z = -0.071 * i + 0.77;
        const auto g = perlinNoiseGradient(x, y, z);
        EXPECT_NEAR(g[0], (perlinNoise(x + h, y, z) - perlinNoise(x - h, y, z)) / (2 * h), 1e-6);
        EXPECT_NEAR(g[1], (perlinNoise(x, y + h, z) - perlinNoise(x, y - h, z)) / (2 * h), 1e-6);
        EXPECT_NEAR(g[2], (perlinNoise(x, y, z + h) - perlinNoise(x, y, z - h)) / (2 * h), 1e-6);
    }
}

}  // namespace
}  // namespace relevo
