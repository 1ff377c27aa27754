// Fractal sums of Perlin noise shared by the noise nodes (double precision, the reference).
#pragma once
#include <array>

namespace relevo {

struct FractalParams {
    double frequency = 1.0;
    double amplitude = 1.0;
    int octaves = 4;
    double lacunarity = 2.0;
    double gain = 0.5;
};

using Vec3d = std::array<double, 3>;

// amplitude · noise(frequency · p + offset)
double noiseAt(const Vec3d& p, double frequency, double amplitude, const Vec3d& offset);
// Σ_i amplitude·gainⁱ · noise(frequency·lacunarityⁱ · p)
double fbm(const Vec3d& p, const FractalParams& f);
// Σ_i amplitude·gainⁱ · |noise(frequency·lacunarityⁱ · p)|  (Perlin's turbulence)
double turbulence(const Vec3d& p, const FractalParams& f);
// The thesis's ridgedmf: n = (offset − |noise(p·freq)|)², sum += n·amp·prev, prev = n.
double ridgedMultifractal(const Vec3d& p, const FractalParams& f, double offset);
// Stripes of the thesis: t = ½ + ½ sin(2π·frequency·x); t² − ½.
double stripes(double x, double frequency);

}  // namespace relevo
