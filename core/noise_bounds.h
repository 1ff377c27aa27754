// Bounds of Perlin noise and of the noise nodes' functions (core/noise_functions.h), for interval
// analysis. The constants are proven in docs/MATH.md "Bounds of Perlin's improved noise" and checked
// by tests/core/perlin_bounds_test.cpp.
#pragma once
#include "core/bounds.h"
#include "core/noise_functions.h"

namespace relevo {

// |perlinNoise(p)| ≤ kPerlinNoiseBound for every p: the maximum over a cell of
// Σ_corners w_c(x) · (sum of the two largest |x − c|_i) is 1.0363538…, rounded up with room to spare
// for the evaluator's rounding.
inline constexpr double kPerlinNoiseBound = 1.0364;
// |∂perlinNoise/∂x_k| ≤ kPerlinPartialBound for each axis k (the per-corner maximum is 3.75, at cell centres).
inline constexpr double kPerlinPartialBound = 3.8;
// |∇perlinNoise| ≤ √3 · kPerlinPartialBound = 6.5818…: a Lipschitz constant of the noise.
inline constexpr double kPerlinGradientBound = 6.59;

// Bounds of noiseAt(p, frequency, amplitude, offset) for p within the given bounds.
ValueBounds noiseBounds(const ValueBounds& p, double frequency, double amplitude, const Vec3d& offset);
ValueBounds fbmBounds(const ValueBounds& p, const FractalParams& f);
ValueBounds turbulenceBounds(const ValueBounds& p, const FractalParams& f);
// Propagates the intervals octave by octave in ridgedMultifractal's own order.
ValueBounds ridgedMultifractalBounds(const ValueBounds& p, const FractalParams& f, double offset);
// The exact range of t² − ½ for the range of sin over 2π · frequency · x (rounding included).
ValueBounds stripesBounds(const ValueBounds& x, double frequency);

}  // namespace relevo
