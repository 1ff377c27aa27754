// Ken Perlin's improved noise (2002), in double precision, exactly as his reference ImprovedNoise.java.
#pragma once
#include <array>

namespace relevo {

// Perlin's permutation, the table both the CPU and the GPU noise are built from.
const std::array<int, 256>& perlinPermutation();

double perlinNoise(double x, double y, double z);

// The analytic gradient of perlinNoise (∂/∂x, ∂/∂y, ∂/∂z), for exact displaced normals.
std::array<double, 3> perlinNoiseGradient(double x, double y, double z);

}  // namespace relevo
