// Fractal noise sums, written in the same operation order as the thesis's Listing 6.
#include "core/noise_functions.h"

#include <cmath>
#include <numbers>

#include "core/perlin.h"

namespace relevo {
namespace {
double noise3(const Vec3d& p, double scale) { return perlinNoise(p[0] * scale, p[1] * scale, p[2] * scale); }
}  // namespace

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
