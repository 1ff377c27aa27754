// The float32 error estimate of the noise, fractal, stripes and sin nodes and its warnings. The
// derivation is in docs/LIMITS.md, "Float32 precision on the GPU"; in short, a GPU argument of
// magnitude m is off by about ulp(m) (its input rounded to float32, then its own product rounded,
// half an ulp each) plus the drift of float32-rounded parameters (frequency·lacunarityⁱ multiplied
// up in float32), and the node's result moves by that times its slope.
#include "core/float_precision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "core/bounds.h"
#include "core/graph.h"
#include "core/noise_bounds.h"
#include "core/surface.h"
#include "core/validate.h"

namespace relevo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// How much Perlin noise moves per unit its argument moves, where the rounding error lands: the
// partial derivatives reach 3.75 at cell centres (noise_bounds.h), but a rounding error is a
// random fraction of an ulp along one axis at a random point, so the largest error seen over a
// surface's many points is about half that worst case (tests/render/float_precision_gpu_test.cpp
// checks this against the GPU).
constexpr double kNoiseSlope = 0.5 * kPerlinPartialBound;
// One octave's noise cannot be further off than the full swing of the noise.
constexpr double kNoiseSwing = 2.0 * kPerlinNoiseBound;

double toFloat(double x) { return double(static_cast<float>(x)); }

// The spacing of the float32 values of magnitude ≤ m other than m itself: the bound m is reached at
// isolated points at most (|p| = 1 at the unit sphere's poles), and there a power of two is exact,
// so the binade below a power-of-two bound is the one that rounds.
double ulpBelow(double m) { return float32Ulp(m * (1.0 - 0x1p-30)); }

// |x̃ − x| for the argument x = p · scale (+ add) the GPU computes from p of magnitude ≤ m:
// p rounded to float32 (½ ulp, scaled), the product rounded (½ ulp), the add rounded (½ ulp), and
// the float32 scale's own distance from the exact one (gpuScale, e.g. a float32 frequency chain).
double argumentError(double m, double scale, double gpuScale, double add = 0.0) {
    const double product = m * scale;
    double e = 0.5 * scale * ulpBelow(m) + 0.5 * ulpBelow(product) + m * std::abs(gpuScale - scale);
    if (add > 0.0) e += 0.5 * ulpBelow(product + add);
    return e;
}

// The error of one octave (or of a lone noise) whose argument is off by `argument`.
double noiseError(double argument) { return std::min(kNoiseSlope * argument, kNoiseSwing); }

// The ridged multifractal's octave i enters the sum twice: as n_i · amp_i · prev and as the next
// octave's prev. With |offset − |noise|| ≤ r (so n ≤ r²), |∂sum/∂noise_i| ≤ 2r (|amp_i| prev + |amp_{i+1}| r²).
double ridgedSlope(double ridgeOffset, double amp, double nextAmp, bool first, bool last) {
    const double r = std::max(std::abs(ridgeOffset), std::abs(ridgeOffset - kPerlinNoiseBound));
    const double prev = first ? 1.0 : r * r;
    return 2.0 * r * (std::abs(amp) * prev + (last ? 0.0 : std::abs(nextAmp) * r * r));
}

// Two significant digits, plainly written between 10⁻³ and 10⁴ (770, 0.12), else as 3.2e+05.
std::string number(double x) {
    char buf[32];
    const double a = std::abs(x);
    if (a >= 1e-3 && a < 1e4)
        std::snprintf(buf, sizeof buf, "%.*f", std::max(0, 1 - int(std::floor(std::log10(a)))), x);
    else
        std::snprintf(buf, sizeof buf, "%.1e", x);
    return buf;
}
// An error estimate beside the tolerance, with enough digits to tell them apart.
std::string errorText(double error) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "estimated GPU error %.2e > %g", error, kGpuResultTolerance);
    return buf;
}

// The largest value ≤ start (over start · 2^(−k/16)) at which error(value) is within the tolerance,
// rounded down to two significant digits; 0 when none above start · 2⁻⁶⁴ is.
template <typename Error>
double largestSafe(double start, Error error) {
    for (int k = 1; k <= 64 * 16; ++k) {
        const double x = start * std::exp2(-k / 16.0);
        if (error(x) > kGpuResultTolerance) continue;
        const double digits = std::pow(10.0, std::floor(std::log10(x)) - 1.0);
        const double rounded = std::floor(x / digits) * digits;
        return error(rounded) <= kGpuResultTolerance ? rounded : x;
    }
    return 0.0;
}

FractalKind fractalKindOf(const std::string& type) {
    return type == "turbulence" ? FractalKind::Turbulence : type == "ridged_multifractal" ? FractalKind::Ridged : FractalKind::Fbm;
}

std::string fractalWarning(const PrecisionCheck& c, double error) {
    const FractalKind kind = fractalKindOf(c.type);
    const FractalParams& f = c.fractal;
    const double top = c.inputMagnitude * f.frequency * std::pow(f.lacunarity, f.octaves - 1);
    std::string advice;
    int safeOctaves = 0;
    for (int n = f.octaves - 1; n >= 1 && !safeOctaves; --n) {
        FractalParams fewer = f;
        fewer.octaves = n;
        if (fractalFloatError(kind, c.inputMagnitude, fewer, c.ridgeOffset) <= kGpuResultTolerance) safeOctaves = n;
    }
    if (safeOctaves) advice = "use at most " + std::to_string(safeOctaves) + " octaves or ";
    const double safeFrequency = largestSafe(f.frequency, [&](double x) {
        FractalParams g = f;
        g.frequency = x;
        return fractalFloatError(kind, c.inputMagnitude, g, c.ridgeOffset);
    });
    advice += "frequency ≤ " + number(safeFrequency);
    return c.type + " node " + std::to_string(c.nodeId) + ": octave " + std::to_string(f.octaves) +
           " samples noise at |p| up to " + number(top) + ", beyond float32's resolution (" + errorText(error) + "); " + advice;
}

// The bounds of a node's input pin as the bounds rules saw them: its source's output, converted, or
// the unlinked fallback (only the position, the noise nodes' p, is a surface fallback here).
std::optional<ValueBounds> inputBounds(const Graph& graph, const ValidatedGraph& validated, const GraphBounds& bounds,
                                       const BoundsDomain& domain, const Node& node, const PinDef& pin) {
    const PinType type = validated.pinType(node, pin);
    auto src = validated.sourceOf.find({node.id, pin.name});
    if (src == validated.sourceOf.end()) {
        if (pin.fallback != InputDefault::Position) return std::nullopt;
        ValueBounds p;
        p.type = PinType::Vec3;
        for (int i = 0; i < 3; ++i) p[i] = domain.position[static_cast<std::size_t>(i)];
        return p;
    }
    auto outputs = bounds.nodes.find(src->second.node);
    const NodeDef* def = findNodeDef(graph.findNode(src->second.node)->type);
    if (outputs == bounds.nodes.end() || !def) return std::nullopt;
    const int o = def->outputIndex(src->second.pin);
    if (o < 0) return std::nullopt;
    return convertBounds(outputs->second[static_cast<std::size_t>(o)], type);
}

}  // namespace

double float32Ulp(double magnitude) {
    const double m = std::abs(magnitude);
    if (!(m >= std::ldexp(1.0, -126))) return std::ldexp(1.0, -149);
    if (!std::isfinite(m)) return kInf;
    return std::ldexp(1.0, std::ilogb(m) - 23);
}

double noiseFloatError(double m, double frequency, double amplitude, double offsetMagnitude) {
    return std::abs(amplitude) * noiseError(argumentError(m, frequency, toFloat(frequency), offsetMagnitude));
}

double fractalFloatError(FractalKind kind, double m, const FractalParams& f, double ridgeOffset) {
    // The octaves' scales as the CPU (double) and the GPU (float32, shaders/lib/fractal.glsl) multiply them up.
    double freq = f.frequency, amp = f.amplitude;
    float gpuFreq = static_cast<float>(f.frequency);
    const float gpuLacunarity = static_cast<float>(f.lacunarity);
    // The octaves' rounding errors are independent (each rounds its own argument), so they add as a
    // root sum of squares rather than all at their worst at once; summing the worst cases warned an
    // octave or two early on fbm (tests/render/float_precision_gpu_test.cpp).
    double sumOfSquares = 0.0;
    for (int i = 0; i < f.octaves; ++i) {
        const double slope = kind == FractalKind::Ridged
                                 ? ridgedSlope(ridgeOffset, amp, amp * f.gain, i == 0, i + 1 == f.octaves)
                                 : std::abs(amp);  // |noise| moves no more than noise
        const double e = slope * noiseError(argumentError(m, freq, double(gpuFreq)));
        sumOfSquares += e * e;
        freq *= f.lacunarity;
        gpuFreq *= gpuLacunarity;
        amp *= f.gain;
    }
    return std::sqrt(sumOfSquares);
}

double stripesFloatError(double m, double frequency) {
    // sin(((frequency · x) · 2) · π) in float32 (shaders/nodes/stripes.glsl): the argument carries the
    // rounding of x, of frequency · x and of the product with π, and the float32 frequency's and π's
    // relative errors; t² − ½ moves by at most |t cos a| ≤ 1 per unit of a.
    const double twoPi = 2.0 * std::numbers::pi;
    const double a = twoPi * frequency * m;
    const double relative = std::abs(toFloat(frequency) - frequency) / std::max(frequency, 1e-300) +
                            std::abs(toFloat(std::numbers::pi) - std::numbers::pi) / std::numbers::pi;
    return std::min(twoPi * (0.5 * frequency * ulpBelow(m) + 0.5 * ulpBelow(frequency * m)) + 0.5 * ulpBelow(a) +
                        a * relative,
                    1.0);
}

double sinFloatError(double m) {
    // x arrives rounded at least twice (its inputs and its own operation, ½ ulp each); |cos| ≤ 1.
    return std::min(ulpBelow(m), 2.0);
}

std::optional<std::string> precisionWarning(const PrecisionCheck& c) {
    const double m = c.inputMagnitude;
    if (!std::isfinite(m)) return std::nullopt;
    const std::string node = c.type + " node " + std::to_string(c.nodeId);
    if (c.type == "noise") {
        const double error = noiseFloatError(m, c.fractal.frequency, c.fractal.amplitude, c.offsetMagnitude);
        if (error <= kGpuResultTolerance) return std::nullopt;
        const double safe = largestSafe(c.fractal.frequency, [&](double x) {
            return noiseFloatError(m, x, c.fractal.amplitude, c.offsetMagnitude);
        });
        return node + ": samples noise at |p| up to " + number(m * c.fractal.frequency + c.offsetMagnitude) +
               ", beyond float32's resolution (" + errorText(error) + "); use frequency ≤ " + number(safe) + (c.offsetMagnitude > 0 ? " or a smaller offset" : "");
    }
    if (c.type == "fbm" || c.type == "turbulence" || c.type == "ridged_multifractal") {
        const double error = fractalFloatError(fractalKindOf(c.type), m, c.fractal, c.ridgeOffset);
        if (error <= kGpuResultTolerance) return std::nullopt;
        return fractalWarning(c, error);
    }
    if (c.type == "stripes") {
        const double error = stripesFloatError(m, c.fractal.frequency);
        if (error <= kGpuResultTolerance) return std::nullopt;
        const double safe = largestSafe(c.fractal.frequency, [&](double x) { return stripesFloatError(m, x); });
        return node + ": sin's argument reaches " + number(2.0 * std::numbers::pi * c.fractal.frequency * m) +
               ", beyond float32's resolution (" + errorText(error) + "); use frequency ≤ " + number(safe);
    }
    if (c.type == "sin") {
        const double error = sinFloatError(m);
        if (error <= kGpuResultTolerance) return std::nullopt;
        const double safe = largestSafe(m, sinFloatError);
        return node + ": argument reaches |x| up to " + number(m) + ", beyond float32's resolution (" + errorText(error) + "); keep |x| ≤ " + number(safe) +
               " (a lower frequency upstream)";
    }
    return std::nullopt;
}

Diagnostics float32PrecisionWarnings(const Graph& graph, const ValidatedGraph& validated) {
    Diagnostics warnings;
    if (!validated.ok) return warnings;
    bool any = false;
    for (const Node& n : graph.nodes) {
        const std::string& t = n.type;
        any = any || t == "noise" || t == "fbm" || t == "turbulence" || t == "ridged_multifractal" || t == "stripes" || t == "sin";
    }
    if (!any) return warnings;  // the interval analysis is not free; most graphs need none of it here
    const BoundsDomain domain = surfaceDomain(graph.settings.surface, SurfaceShape{});
    const GraphBounds bounds = graphBounds(graph, validated, domain);  // image nodes: unbounded, so not judged
    for (NodeId id : validated.order) {
        const Node& node = *graph.findNode(id);
        const NodeDef* def = findNodeDef(node.type);
        if (!def) continue;
        PrecisionCheck check;
        check.type = node.type;
        check.nodeId = id;
        const auto number = [&](const char* name) { return graph.param(node, name).number[0]; };
        if (node.type == "noise") {
            check.fractal = {number("frequency"), number("amplitude"), 1, 1.0, 1.0};
            const auto offset = graph.param(node, "offset").number;
            check.offsetMagnitude = std::max({std::abs(offset[0]), std::abs(offset[1]), std::abs(offset[2])});
        } else if (node.type == "fbm" || node.type == "turbulence" || node.type == "ridged_multifractal") {
            check.fractal = {number("frequency"), number("amplitude"), graph.param(node, "octaves").asInt(), number("lacunarity"),
                             number("gain")};
            if (node.type == "ridged_multifractal") check.ridgeOffset = number("offset");
        } else if (node.type == "stripes") {
            check.fractal.frequency = number("frequency");
        } else if (node.type != "sin") {
            continue;
        }
        // The input whose magnitude is judged: the noise nodes' point p, the x of stripes and sin.
        const int judged = def->inputIndex(node.type == "stripes" || node.type == "sin" ? "x" : "p");
        if (judged < 0) continue;
        const auto input = inputBounds(graph, validated, bounds, domain, node, def->inputs[static_cast<std::size_t>(judged)]);
        if (!input || !input->bounded()) continue;
        check.inputMagnitude = input->magnitude();
        if (auto message = precisionWarning(check))
            warnings.push_back(Diagnostic::warning(ErrorCode::Precision, *message).onNode(id));
    }
    return warnings;
}

}  // namespace relevo
