// Fractal noise sums, written in the same operation order as the thesis's Listing 6.
#include "core/noise_functions.h"

#include <cmath>
#include <numbers>

#include "core/perlin.h"

namespace relevo {
namespace {
double noise3(const Vec3d& p, double scale) { return perlinNoise(p[0] * scale, p[1] * scale, p[2] * scale); }

// ∇_p noise(scale · p), at the same sample point noise3 reads.
Vec3d noise3Gradient(const Vec3d& p, double scale) {
    const std::array<double, 3> g = perlinNoiseGradient(p[0] * scale, p[1] * scale, p[2] * scale);
    return {g[0] * scale, g[1] * scale, g[2] * scale};
}

// a + s · b
Vec3d addScaled(const Vec3d& a, double s, const Vec3d& b) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
}  // namespace

double signOf(double x) { return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0; }

double noiseAt(const Vec3d& p, double frequency, double amplitude, const Vec3d& offset) {
    return amplitude * perlinNoise(p[0] * frequency + offset[0], p[1] * frequency + offset[1],
                                   p[2] * frequency + offset[2]);
}

double fbm(const Vec3d& p, const FractalParams& f) {
    double sum = 0.0, freq = f.frequency, amp = f.amplitude;
    for (int i = 0; i < f.octaves; ++i) {
        sum += amp * noise3(p, freq);
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

double turbulence(const Vec3d& p, const FractalParams& f) {
    double sum = 0.0, freq = f.frequency, amp = f.amplitude;
    for (int i = 0; i < f.octaves; ++i) {
        sum += amp * std::abs(noise3(p, freq));
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

double ridgedMultifractal(const Vec3d& p, const FractalParams& f, double offset) {
    double sum = 0.0, freq = f.frequency, amp = f.amplitude, prev = 1.0;
    for (int i = 0; i < f.octaves; ++i) {
        double n = offset - std::abs(noise3(p, freq));
        n = n * n;
        sum += n * amp * prev;
        prev = n;
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

double stripes(double x, double frequency) {
    const double t = 0.5 + 0.5 * std::sin(frequency * x * 2 * std::numbers::pi);
    return t * t - 0.5;
}

}  // namespace relevo

namespace relevo {

Vec3d noiseAtGradient(const Vec3d& p, double frequency, double amplitude, const Vec3d& offset) {
    const std::array<double, 3> g = perlinNoiseGradient(p[0] * frequency + offset[0], p[1] * frequency + offset[1],
                                                        p[2] * frequency + offset[2]);
    const double s = amplitude * frequency;
    return {s * g[0], s * g[1], s * g[2]};
}

Vec3d fbmGradient(const Vec3d& p, const FractalParams& f) {
    Vec3d sum{0, 0, 0};
    double freq = f.frequency, amp = f.amplitude;
    for (int i = 0; i < f.octaves; ++i) {
        sum = addScaled(sum, amp, noise3Gradient(p, freq));
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

Vec3d turbulenceGradient(const Vec3d& p, const FractalParams& f) {
    Vec3d sum{0, 0, 0};
    double freq = f.frequency, amp = f.amplitude;
    for (int i = 0; i < f.octaves; ++i) {
        sum = addScaled(sum, amp * signOf(noise3(p, freq)), noise3Gradient(p, freq));
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

Vec3d ridgedMultifractalGradient(const Vec3d& p, const FractalParams& f, double offset) {
    // sum += n·amp·prev with n = (offset − |m|)²: d sum += amp·(dn·prev + n·dprev), dn = −2(offset − |m|)·sign(m)·dm.
    Vec3d sum{0, 0, 0}, prevGradient{0, 0, 0};
    double freq = f.frequency, amp = f.amplitude, prev = 1.0;
    for (int i = 0; i < f.octaves; ++i) {
        const double m = noise3(p, freq);
        const double ridge = offset - std::abs(m);
        const double n = ridge * ridge;
        const Vec3d nGradient = addScaled({0, 0, 0}, -2.0 * ridge * signOf(m), noise3Gradient(p, freq));
        sum = addScaled(addScaled(sum, amp * prev, nGradient), amp * n, prevGradient);
        prev = n;
        prevGradient = nGradient;
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

double stripesDerivative(double x, double frequency) {
    // out = t² − ½, t = ½ + ½ sin θ, θ = 2π·frequency·x: out' = 2t · ½ cos θ · 2π·frequency.
    const double theta = frequency * x * 2 * std::numbers::pi;
    const double t = 0.5 + 0.5 * std::sin(theta);
    return t * std::cos(theta) * (frequency * 2 * std::numbers::pi);
}

}  // namespace relevo
