// Ken Perlin's improved noise (2002), in double precision, exactly as his reference ImprovedNoise.java.
#pragma once
#include <array>

namespace relevo {

// Perlin's permutation, the table both the CPU and the GPU noise are built from.
const std::array<int, 256>& perlinPermutation();

// Defined for every double, without undefined behaviour: the cell index floor(x) & 255 is wrapped
// in floating point (exact) before any conversion to int, so results are Perlin's for |x| < 2³¹ and
// the same 256-periodic noise beyond, up to ±1e300 (past 2⁵² every double is an integer, so that
// axis's offset in its cell is 0). An infinite or NaN coordinate gives NaN
// (tests/core/numeric_guards_test.cpp).
double perlinNoise(double x, double y, double z);

// The analytic gradient of perlinNoise (∂/∂x, ∂/∂y, ∂/∂z), for exact displaced normals; NaN
// components for an infinite or NaN coordinate, as perlinNoise.
std::array<double, 3> perlinNoiseGradient(double x, double y, double z);

// The gradient vector of a corner hash (the low 4 bits pick one of 12 cube edges): what Perlin's grad()
// dots with, shared by the simplex noise of core/simplex_noise.cpp.
std::array<double, 3> perlinGradientVector(int hash);

}  // namespace relevo
