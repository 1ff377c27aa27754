// Interval bounds of the noise functions, written in the same operation order as noise_functions.cpp
// so each interval bounds the rounded value (interval.h).
#include "core/noise_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/perlin.h"

namespace relevo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Interval kNoise{-kPerlinNoiseBound, kPerlinNoiseBound};

using Box = std::array<Interval, 3>;

// The box perlinNoise's argument p · scale + offset stays in (the evaluator's operations).
Box argumentBox(const ValueBounds& p, double scale, const Vec3d& offset = {0, 0, 0}) {
    Box a;
    for (std::size_t i = 0; i < 3; ++i) a[i] = p[static_cast<int>(i)] * Interval::point(scale) + Interval::point(offset[i]);
    return a;
}

// perlinNoise is finite (and within its bound) wherever its argument is finite; inf gives NaN.
bool bounded(const Box& a) { return a[0].bounded() && a[1].bounded() && a[2].bounded(); }

// perlinNoise over a bounded box: the global bound, narrowed around the value at the box's centre
// by the Lipschitz bound when the box is small (|noise(a) − noise(c)| ≤ G |a − c|). The 10⁻¹²
// covers the evaluator's rounding of both values, some 10⁻¹⁵.
Interval noiseOver(const Box& a) {
    double centre[3], radius = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        centre[i] = 0.5 * a[i].lo + 0.5 * a[i].hi;
        const double half = 0.5 * a[i].hi - 0.5 * a[i].lo;
        radius = std::hypot(radius, half);
    }
    const double reach = kPerlinGradientBound * radius + 1e-12;
    if (!(reach < kPerlinNoiseBound)) return kNoise;
    const double n = perlinNoise(centre[0], centre[1], centre[2]);
    return interval::intersect(kNoise, {n - reach, n + reach});
}

ValueBounds unknown() {
    ValueBounds v;
    v.c[0] = Interval::entire();
    v.rate = kInf;
    v.frequency = kInf;
    return v;
}

// A fractal sum's octaves: scale (frequency) and amplitude as the evaluator's loop computes them.
// octave(freq, amp, noise) gets the octave's bounds of noise3(p, freq).
template <typename Octave>
bool forEachOctave(const FractalParams& f, const ValueBounds& p, Octave octave) {
    double freq = f.frequency, amp = f.amplitude;
    for (int i = 0; i < f.octaves; ++i) {
        const Box a = argumentBox(p, freq);
        if (!bounded(a)) return false;
        octave(freq, amp, noiseOver(a));
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return true;
}

}  // namespace

ValueBounds noiseBounds(const ValueBounds& p, double frequency, double amplitude, const Vec3d& offset) {
    const Box a = argumentBox(p, frequency, offset);
    if (!bounded(a)) return unknown();
    ValueBounds v;
    v.c[0] = Interval::point(amplitude) * noiseOver(a);
    v.rate = rateProduct(std::abs(amplitude) * frequency * kPerlinGradientBound, p.rate);
    v.frequency = amplitude == 0.0 ? 0.0 : rateProduct(frequency, p.rate);
    return v;
}

ValueBounds fbmBounds(const ValueBounds& p, const FractalParams& f) {
    ValueBounds v;
    const bool ok = forEachOctave(f, p, [&](double freq, double amp, const Interval& noise) {
        v.c[0] = v.c[0] + Interval::point(amp) * noise;
        v.rate += rateProduct(std::abs(amp) * freq * kPerlinGradientBound, p.rate);
        if (amp != 0.0) v.frequency = std::max(v.frequency, rateProduct(freq, p.rate));
    });
    return ok ? v : unknown();
}

ValueBounds turbulenceBounds(const ValueBounds& p, const FractalParams& f) {
    ValueBounds v;
    const bool ok = forEachOctave(f, p, [&](double freq, double amp, const Interval& noise) {
        // |noise| has the noise's Lipschitz constant.
        v.c[0] = v.c[0] + Interval::point(amp) * interval::abs(noise);
        v.rate += rateProduct(std::abs(amp) * freq * kPerlinGradientBound, p.rate);
        if (amp != 0.0) v.frequency = std::max(v.frequency, rateProduct(freq, p.rate));
    });
    return ok ? v : unknown();
}

ValueBounds ridgedMultifractalBounds(const ValueBounds& p, const FractalParams& f, double offset) {
    // sum += n · amp · prev with n = (offset − |noise|)², prev = the previous octave's n (1 at first).
    ValueBounds v;
    Interval prev = Interval::point(1.0);
    double prevRate = 0.0;
    const bool ok = forEachOctave(f, p, [&](double freq, double amp, const Interval& noise) {
        const Interval ridge = Interval::point(offset) - interval::abs(noise);
        const double ridgeRate = rateProduct(freq * kPerlinGradientBound, p.rate);
        const Interval n = interval::square(ridge);
        const double nRate = rateProduct(2.0 * ridge.magnitude(), ridgeRate);
        v.c[0] = v.c[0] + (n * Interval::point(amp)) * prev;
        // |d(n · prev)| ≤ |n| |d prev| + |prev| |d n|.
        v.rate += std::abs(amp) * (rateProduct(n.magnitude(), prevRate) + rateProduct(prev.magnitude(), nRate));
        if (amp != 0.0) v.frequency = std::max(v.frequency, rateProduct(freq, p.rate));
        prev = n;
        prevRate = nRate;
    });
    return ok ? v : unknown();
}

ValueBounds stripesBounds(const ValueBounds& x, double frequency) {
    // t = 0.5 + 0.5 · sin(frequency · x · 2 · π) in the evaluator's left-to-right order; t ≥ 0.
    const Interval angle = Interval::point(frequency) * x[0] * Interval::point(2.0) * Interval::point(std::numbers::pi);
    const Interval t = Interval::point(0.5) + Interval::point(0.5) * interval::sin(angle);
    ValueBounds v;
    v.c[0] = interval::square(t) - Interval::point(0.5);
    // d(t² − ½)/dθ = t cos θ = ½ (1 + sin θ) cos θ, at most 3√3/8 = 0.6495… in magnitude; θ' = 2π f x'.
    v.rate = rateProduct(0.6496 * 2.0 * std::numbers::pi * frequency, x.rate);
    // t² holds the second harmonic of the stripes (sin² θ = (1 − cos 2θ) / 2).
    v.frequency = x.frequency + 2.0 * rateProduct(frequency, x.rate);
    return v;
}

}  // namespace relevo
