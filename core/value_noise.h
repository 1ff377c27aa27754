// Value noise: random values at the integer lattice, blended with Perlin's quintic fade, so the
// derivative is continuous (C²). Lattice values come from Perlin's permutation (core/lattice_hash.h),
// the same corner hashes as core/perlin.cpp reads, so the GLSL (shaders/lib/value_noise.glsl) agrees.
#pragma once
#include <array>

namespace relevo {

// A noise value with its gradient (∂/∂x, ∂/∂y, ∂/∂z).
struct NoiseSample {
    double value = 0.0;
    std::array<double, 3> gradient{0, 0, 0};
};

// Lattice value at corner c: P[corner hash] / 127.5 − 1, in [−1, 1]; the noise is a convex blend of
// 8 of them, so |valueNoise| ≤ 1 everywhere and it equals the lattice value at integer points.
NoiseSample valueNoise(double x, double y, double z);
// The lattice value of the integer point (x, y, z) (wrapped & 255), what valueNoise gives there.
double valueNoiseLattice(int x, int y, int z);

// |∂valueNoise/∂x_k| ≤ fade'(½) · 2 = 3.75 per axis, so |∇| ≤ 3.75 · √3.
inline constexpr double kValueNoiseGradientBound = 6.5;

}  // namespace relevo
