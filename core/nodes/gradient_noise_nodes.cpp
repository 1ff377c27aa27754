// GradientNoise node types (core/nodes/node_groups.h): value noise, simplex noise, fBm over a chosen
// basis and Perlin-fBm domain warping, each with its CPU reference (core/value_noise.h,
// core/simplex_noise.h, core/voronoi.h, core/noise_functions.h), exact derivatives and bounds.
#include <cmath>

#include "core/node_builders.h"
#include "core/nodes/node_groups.h"
#include "core/nodes/noise_basis_support.h"
#include "core/noise_bounds.h"
#include "core/simplex_noise.h"
#include "core/value_noise.h"
#include "core/voronoi.h"

namespace relevo {

using namespace node_builders;
using namespace noise_basis;

namespace {

using Sampler3 = NoiseSample (*)(double, double, double);

NoiseSample simplex2AsSample3(double x, double y, double) { return simplexNoise2(x, y); }
NoiseSample valueNoise2AsSample3(double x, double y, double) { return valueNoise(x, y, 0.0); }

// A single-octave basis node: amplitude · noise(frequency · p + offset) over a vec3 p (or a vec2 uv,
// sampled on the plane z = 0 of the noise's space for value noise, the 2D noise for simplex).
NodeDef basisNode(std::string type, std::string title, std::string description, bool planar, Sampler3 sample, double bound,
                  double gradientBound) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Noise;
    d.description = std::move(description);
    d.noiseEvaluations = 1;  // one lattice hash chain and at most 8 corners: no more than a Perlin sample
    d.inputs = {planar ? fallback("uv", PinType::Vec2, InputDefault::Uv, "Point to sample (unlinked: the surface uv)")
                       : fallback("p", PinType::Vec3, InputDefault::Position,
                                  "Point to sample (unlinked: the undisplaced object-space position)")};
    d.outputs = {output("out", PinType::Float, "Noise value")};
    d.params = {floatParam("frequency", 1.0, 0.0, 1000.0, "Scale applied to the point"),
                floatParam("amplitude", 1.0, -100.0, 100.0, "Scale applied to the result"),
                planar ? vec2Param("offset", 0.0, 0.0, -1e4, 1e4, "Shift applied after the frequency")
                       : vec3Param("offset", {0, 0, 0}, -1e4, 1e4, "Shift applied after the frequency")};
    const InputHandle point = inputHandle(d, planar ? "uv" : "p");
    const ParamHandle frequency = paramHandle(d, "frequency"), amplitude = paramHandle(d, "amplitude"),
                      offset = paramHandle(d, "offset");
    const int dims = planar ? 2 : 3;
    auto at = [=](const NodeEvalContext& c) {
        const Value& p = in(c, point);
        const auto& o = paramValue(c, offset).number;
        const double f = num(c, frequency);
        return sample(p[0] * f + o[0], p[1] * f + o[1], dims == 3 ? p[2] * f + o[2] : 0.0);
    };
    d.evaluate = [=](const NodeEvalContext& c, std::span<Value> out) { out[0] = Value::scalar(num(c, amplitude) * at(c).value); };
    d.tangent = [=](const NodeTangentContext& c, std::span<Value> out) {
        const NoiseSample s = at(c.values);
        const double scale = num(c.values, amplitude) * num(c.values, frequency);
        for (std::size_t k = 0; k < c.count(); ++k) {
            const Value& dp = inputTangent(c, point, k);
            double sum = 0.0;
            for (int i = 0; i < dims; ++i) sum += s.gradient[static_cast<std::size_t>(i)] * dp[i];
            out[k] = Value::scalar(scale * sum);
        }
    };
    d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> out) {
        out[0] = scaledRange(in(c, point), -bound, bound, num(c, amplitude), num(c, frequency), gradientBound);
    };
    return d;
}

// [SECTION] fractal: fBm over a basis
enum class FractalBasis { Simplex = 0, Value = 1, VoronoiF1 = 2 };

NoiseSample fractalBasisSample(FractalBasis basis, double x, double y, double z) {
    switch (basis) {
        case FractalBasis::Simplex: return simplexNoise3(x, y, z);
        case FractalBasis::Value: return valueNoise(x, y, z);
        case FractalBasis::VoronoiF1: break;
    }
    const VoronoiSample v = voronoi3(x, y, z, 1.0, VoronoiFeature::F1, VoronoiMetric::Euclidean);
    return {v.distance, v.gradient};
}

// Σ_i amplitude·gainⁱ · basis(frequency·lacunarityⁱ · p), and its gradient Σ_i amplitude·gainⁱ · freqᵢ · ∇basis.
NoiseSample fractalSum(const Vec3d& p, const FractalParams& f, FractalBasis basis) {
    NoiseSample sum;
    double freq = f.frequency, amp = f.amplitude;
    for (int i = 0; i < f.octaves; ++i) {
        const NoiseSample s = fractalBasisSample(basis, p[0] * freq, p[1] * freq, p[2] * freq);
        sum.value += amp * s.value;
        for (std::size_t k = 0; k < 3; ++k) sum.gradient[k] += amp * freq * s.gradient[k];
        freq *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

NodeDef fractalDef() {
    std::vector<ParamDef> params = fractalParamDefs(1.0, 1.0, 4);
    params.push_back(enumParam("basis", 0, {"simplex", "value", "voronoi_f1"},
                               "Noise summed: simplex, value noise, or Voronoi F1 (Euclidean, jitter 1)"));
    NodeDef d = fractalNode(noiseNode("fractal", "Fractal noise (basis)",
                                      "fBm over a chosen basis: Σ amplitude·gainⁱ · basis(frequency·lacunarityⁱ · p)",
                                      std::move(params)));
    const InputHandle point = inputHandle(d, "p");
    const FractalHandles h(d.params);
    const ParamHandle basisParam = paramHandle(d, "basis");
    d.specialisedParams = {indexOf(basisParam)};  // the generated programs compile only the chosen basis
    // Of a context or of the parameters themselves (noiseCost).
    auto basisOf = [basisParam](const auto& from) { return static_cast<FractalBasis>(intOf(from, basisParam)); };
    d.evaluate = [=](const NodeEvalContext& c, std::span<Value> out) {
        out[0] = Value::scalar(fractalSum(vec3Of(in(c, point)), h.read(c), basisOf(c)).value);
    };
    d.tangent = gradientTangent(point, [=](const NodeEvalContext& c) {
        const auto g = fractalSum(vec3Of(in(c, point)), h.read(c), basisOf(c)).gradient;
        return Vec3d{g[0], g[1], g[2]};
    });
    d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> out) {
        const ValueBounds& p = in(c, point);
        if (!pointBounded(p)) {
            out[0] = unknownBounds();
            return;
        }
        const FractalParams f = h.read(c);
        const FractalBasis basis = basisOf(c);
        const double lo = basis == FractalBasis::Simplex ? -kSimplex3Bound : basis == FractalBasis::Value ? -1.0 : 0.0;
        const double hi = basis == FractalBasis::Simplex ? kSimplex3Bound : basis == FractalBasis::Value ? 1.0 : std::sqrt(3.0);
        const double lipschitz = basis == FractalBasis::Simplex ? kSimplex3GradientBound
                                 : basis == FractalBasis::Value ? kValueNoiseGradientBound
                                                                : 1.0;
        ValueBounds v;
        double freq = f.frequency, amp = f.amplitude;
        for (int i = 0; i < f.octaves; ++i) {
            const double slack = 1e-9 * std::max(std::abs(lo), std::abs(hi));
            v[0] = v[0] + Interval::point(amp) * Interval{lo - slack, hi + slack};
            v.rate += rateProduct(std::abs(amp) * freq * lipschitz, p.rate);
            if (amp != 0.0) v.frequency = std::max(v.frequency, rateProduct(freq, p.rate));
            freq *= f.lacunarity;
            amp *= f.gain;
        }
        out[0] = v;
    };
    // Per octave (octaveLoop): a simplex or value octave costs about one Perlin sample; a Voronoi
    // octave searches 27 cells (6 permutation lookups each: 162 against Perlin's 14), about 8.
    d.noiseCost = [basisOf](Params p) { return basisOf(p) == FractalBasis::VoronoiF1 ? 8 : 1; };
    return d;
}

// [SECTION] domain_warp: p + strength · (fbm(p + o₁), fbm(p + o₂), fbm(p + o₃))
constexpr Vec3d kWarpOffsets[3] = {{0.0, 0.0, 0.0}, {5.2, 1.3, 2.8}, {1.7, 9.2, 4.4}};  // shaders/nodes/domain_warp.glsl

Vec3d plus(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

NodeDef domainWarpDef() {
    NodeDef d;
    d.type = "domain_warp";
    d.title = "Domain warp";
    d.category = NodeCategory::Vector;
    d.description = "p + strength · (fbm(p + o₁), fbm(p + o₂), fbm(p + o₃)): Perlin fBm (gain ½, lacunarity 2) bends the space";
    d.inputs = {fallback("p", PinType::Vec3, InputDefault::Position, "Point to warp (unlinked: the object-space position)")};
    d.outputs = {output("out", PinType::Vec3, "Warped point")};
    d.params = {floatParam("strength", 0.5, -100.0, 100.0, "How far the point moves per unit of noise"),
                floatParam("frequency", 1.0, 0.0, 1000.0, "Frequency of the warping fBm's first octave"),
                intParam("octaves", 4, 1, 16, "Octaves of the warping fBm")};
    const InputHandle point = inputHandle(d, "p");
    const ParamHandle strength = paramHandle(d, "strength"), frequency = paramHandle(d, "frequency"),
                      octaves = paramHandle(d, "octaves");
    auto fractal = [=](const auto& c) { return FractalParams{num(c, frequency), 1.0, intOf(c, octaves), 2.0, 0.5}; };
    d.evaluate = [=](const NodeEvalContext& c, std::span<Value> out) {
        const Vec3d p = vec3Of(in(c, point));
        const FractalParams f = fractal(c);
        const double s = num(c, strength);
        out[0] = Value::vec3(p[0] + s * fbm(plus(p, kWarpOffsets[0]), f), p[1] + s * fbm(plus(p, kWarpOffsets[1]), f),
                             p[2] + s * fbm(plus(p, kWarpOffsets[2]), f));
    };
    // The Jacobian: d ↦ d + strength · (∇n₁·d, ∇n₂·d, ∇n₃·d).
    d.tangent = [=](const NodeTangentContext& c, std::span<Value> out) {
        const Vec3d p = vec3Of(in(c.values, point));
        const FractalParams f = fractal(c.values);
        const double s = num(c.values, strength);
        Vec3d g[3];
        for (std::size_t k = 0; k < 3; ++k) g[k] = fbmGradient(plus(p, kWarpOffsets[k]), f);
        for (std::size_t k = 0; k < c.count(); ++k) {
            const Value& dp = inputTangent(c, point, k);
            Value o = Value::vec3(0, 0, 0);
            for (std::size_t i = 0; i < 3; ++i)
                o[int(i)] = dp[int(i)] + s * (g[i][0] * dp[0] + g[i][1] * dp[1] + g[i][2] * dp[2]);
            out[k] = o;
        }
    };
    d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> out) {
        const ValueBounds& p = in(c, point);
        if (!pointBounded(p)) {
            out[0] = unknownBounds(PinType::Vec3);
            return;
        }
        const FractalParams f = fractal(c);
        const double s = num(c, strength);
        ValueBounds v;
        v.type = PinType::Vec3;
        double noiseRate = 0.0;
        v.frequency = p.frequency;
        for (std::size_t k = 0; k < 3; ++k) {
            const ValueBounds n = fbmBounds(transformBounds(p, {1, 1, 1}, kWarpOffsets[k]), f);
            v[int(k)] = s == 0.0 ? p[int(k)] : p[int(k)] + Interval::point(s) * n[0];
            noiseRate = std::max(noiseRate, n.rate);
            if (s != 0.0) v.frequency = std::max(v.frequency, n.frequency);
        }
        // |Δout| ≤ |Δp| + |strength| · |(Δn₁, Δn₂, Δn₃)| ≤ |Δp| + |strength| · √3 · max rate.
        v.rate = p.rate + (s == 0.0 ? 0.0 : rateProduct(std::abs(s) * std::sqrt(3.0), noiseRate));
        out[0] = v;
    };
    d.noiseCost = [octaves](Params p) { return 3 * intOf(p, octaves); };
    d.noiseEvaluations = 3;
    return d;
}

}  // namespace

void addGradientNoiseNodes(std::vector<NodeDef>& lib) {
    lib.push_back(basisNode("value_noise", "Value noise", "amplitude · value(frequency · p + offset): lattice values blended with a quintic fade, in [−amplitude, amplitude]",
                            false, valueNoise, 1.0, kValueNoiseGradientBound));
    lib.push_back(basisNode("value_noise_2d", "Value noise 2D", "Value noise over uv: amplitude · value(frequency · uv + offset, 0), in [−amplitude, amplitude]",
                            true, valueNoise2AsSample3, 1.0, kValueNoiseGradientBound));
    lib.push_back(basisNode("simplex", "Simplex noise", "amplitude · simplex(frequency · p + offset): Perlin's simplex noise, about [−1, 1] (proven |·| ≤ 3.86)",
                            false, simplexNoise3, kSimplex3Bound, kSimplex3GradientBound));
    lib.push_back(basisNode("simplex_2d", "Simplex noise 2D", "amplitude · simplex(frequency · uv + offset) over uv, about [−1, 1] (proven |·| ≤ 2.72)",
                            true, simplex2AsSample3, kSimplex2Bound, kSimplex2GradientBound));
    lib.push_back(fractalDef());
    lib.push_back(domainWarpDef());
}

}  // namespace relevo
