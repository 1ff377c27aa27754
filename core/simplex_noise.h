// Simplex noise (Perlin 2001, in Gustavson's formulation "simplexnoise1234"): gradients from Perlin's
// permutation (core/lattice_hash.h) as in core/perlin.cpp (3D: Perlin's 12 edge directions, 2D: the
// 8 directions (±1, ±2), (±2, ±1)), radial kernel (½ − |d|²)⁴, with its analytic gradient. The
// GLSL twin is shaders/lib/simplex_noise.glsl.
#pragma once
#include "core/value_noise.h"  // NoiseSample

namespace relevo {

// The factors that scale the kernel sums to about [−1, 1] (sampled maxima ≈ 0.96 (3D) and 0.97 (2D)).
inline constexpr double kSimplex3Scale = 74.0;
inline constexpr double kSimplex2Scale = 44.0;

// Proven bounds (docs/MATH.md "Noise bases"): a corner's kernel t⁴ |g·d| with t = ½ − |d|² is at most
// |g| · max_r (½ − r²)⁴ r = |g| · 0.0091977 (r² = 1/18), and at most 4 (3D) or 3 (2D) corners reach a
// point: |simplex3| ≤ 74 · 4 · √2 · 0.0091977 = 3.851 and |simplex2| ≤ 44 · 3 · √5 · 0.0091977 = 2.715.
// Sampled maxima are far below (tests/core/noise_basis_nodes_test.cpp checks both).
inline constexpr double kSimplex3Bound = 3.86;
inline constexpr double kSimplex2Bound = 2.72;
// Gradient bounds: per corner |∇(t⁴ g·d)| ≤ |g| · max_s ((½ − s)⁴ + 8 (½ − s)³ s) ≤ |g| · 0.0788.
inline constexpr double kSimplex3GradientBound = 74.0 * 4 * 1.4143 * 0.0788;
inline constexpr double kSimplex2GradientBound = 44.0 * 3 * 2.2361 * 0.0788;

NoiseSample simplexNoise3(double x, double y, double z);
NoiseSample simplexNoise2(double x, double y);  // gradient[2] = 0

}  // namespace relevo
