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

// Their exact derivatives: gradients with respect to p (docs/MATH.md, "Derivatives of the node library
// and the exact displaced normal"). |n| is differentiated as sign(n)·n' with sign(0) = 0.
Vec3d noiseAtGradient(const Vec3d& p, double frequency, double amplitude, const Vec3d& offset);
Vec3d fbmGradient(const Vec3d& p, const FractalParams& f);
Vec3d turbulenceGradient(const Vec3d& p, const FractalParams& f);
// Through (offset − |noise|)² and through the previous octave's weight prev.
Vec3d ridgedMultifractalGradient(const Vec3d& p, const FractalParams& f, double offset);
// d stripes / dx.
double stripesDerivative(double x, double frequency);

// sign(x) with sign(0) = 0: the derivative of |x| chosen at its kink (the GLSL twin uses sign() too).
double signOf(double x);

}  // namespace relevo
