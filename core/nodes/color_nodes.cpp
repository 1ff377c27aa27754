// Colour node types (core/nodes/node_groups.h): mix_color (Blender's Mix, colour mode, with its blend
// modes) and hsv (Blender's Hue/Saturation/Value, after Cycles' formulas). Each formula is a template
// on double and Dual (core/nodes/alu_support.h). GLSL twins: shaders/nodes/<type>.glsl.
#include "core/node_builders.h"
#include "core/nodes/alu_support.h"
#include "core/nodes/node_groups.h"

namespace relevo {

using namespace node_builders;
using namespace alu;

namespace {


enum Blend { kMix, kDarken, kMultiply, kLighten, kScreen, kAdd, kSubtract, kDifference, kOverlay, kSoftLight };

template <typename T>
T lerp(T a, T b, T t) { return a * (1.0 - t) + b * t; }

// One channel of Cycles' svm_mix_* for blend mode `mode`, factor t.
template <typename T>
T blend(int mode, T a, T b, T t) {
    const T tm = 1.0 - t;
    switch (mode) {
        case kDarken: return minOf(a, b) * t + a * tm;
        case kMultiply: return lerp(a, a * b, t);
        case kLighten: return maxOf(a, b * t);
        case kScreen: return 1.0 - (tm + t * (1.0 - b)) * (1.0 - a);
        case kAdd: return lerp(a, a + b, t);
        case kSubtract: return lerp(a, a - b, t);
        case kDifference: return lerp(a, absOf(a - b), t);
        case kOverlay: return val(a) < 0.5 ? a * (tm + 2.0 * t * b) : 1.0 - (tm + 2.0 * t * (1.0 - b)) * (1.0 - a);
        case kSoftLight: {
            const T screen = 1.0 - (1.0 - b) * (1.0 - a);
            return tm * a + t * ((1.0 - a) * b * a + a * screen);
        }
        default: return lerp(a, b, t);
    }
}
Interval P(double x) { return Interval::point(x); }
Interval blendBounds(int mode, const Interval& a, const Interval& b, const Interval& t) {
    const Interval tm = P(1.0) - t;
    auto lerpI = [](const Interval& x, const Interval& y, const Interval& f) { return x * (P(1.0) - f) + y * f; };
    switch (mode) {
        case kDarken: return interval::min(a, b) * t + a * tm;
        case kMultiply: return lerpI(a, a * b, t);
        case kLighten: return interval::max(a, b * t);
        case kScreen: return P(1.0) - (tm + t * (P(1.0) - b)) * (P(1.0) - a);
        case kAdd: return lerpI(a, a + b, t);
        case kSubtract: return lerpI(a, a - b, t);
        case kDifference: return lerpI(a, interval::abs(a - b), t);
        case kOverlay: {
            if (!a.bounded()) return Interval::entire();
            auto low = [&](const Interval& x) { return x * (tm + P(2.0) * t * b); };
            auto high = [&](const Interval& x) { return P(1.0) - (tm + P(2.0) * t * (P(1.0) - b)) * (P(1.0) - x); };
            if (a.hi < 0.5) return low(a);
            if (a.lo >= 0.5) return high(a);
            return interval::hull(low({a.lo, 0.5}), high({0.5, a.hi}));
        }
        case kSoftLight: {
            const Interval screen = P(1.0) - (P(1.0) - b) * (P(1.0) - a);
            return tm * a + t * ((P(1.0) - a) * b * a + a * screen);
        }
        default: return lerpI(a, b, t);
    }
}

struct MixParams {
    int mode;
    bool clampFactor, clampResult;
};
template <typename T>
V3<T> mixColor(T fac, const V3<T>& a, const V3<T>& b, const MixParams& m) {
    const T t = m.clampFactor ? clampOf(fac, 0.0, 1.0) : fac;
    V3<T> r;
    for (std::size_t i = 0; i < 3; ++i) {
        r[i] = blend(m.mode, a[i], b[i], t);
        if (m.clampResult) r[i] = clampOf(r[i], 0.0, 1.0);
    }
    return r;
}

// Cycles' rgb_to_hsv, hsv_to_rgb and svm_node_hsv: hue shifted by hue − ½ (wrapped), saturation
// scaled and clamped to [0, 1], value scaled, mixed with the input by fac, negatives clamped to 0.
template <typename T>
V3<T> hsvAdjust(const V3<T>& rgb, T fac, double hue, double saturation, double value) {
    const T cmax = maxOf(rgb[0], maxOf(rgb[1], rgb[2]));
    const T cmin = minOf(rgb[0], minOf(rgb[1], rgb[2]));
    const T delta = cmax - cmin;
    T h(0.0), s(0.0);
    if (val(cmax) != 0.0) s = delta / cmax;
    if (val(s) != 0.0) {
        const V3<T> c{(cmax - rgb[0]) / delta, (cmax - rgb[1]) / delta, (cmax - rgb[2]) / delta};
        if (val(rgb[0]) == val(cmax)) h = c[2] - c[1];
        else if (val(rgb[1]) == val(cmax)) h = 2.0 + c[0] - c[2];
        else h = 4.0 + c[1] - c[0];
        h = h / 6.0;
        if (val(h) < 0.0) h = h + 1.0;
    }
    h = h + hue + 0.5;
    h = h - floorOf(h);
    s = clampOf(s * saturation, 0.0, 1.0);
    const T v = cmax * value;
    V3<T> out{v, v, v};
    if (val(s) != 0.0) {
        if (val(h) == 1.0) h = T(0.0);
        h = h * 6.0;
        const double sector = std::floor(val(h));
        const T f = h - sector;
        const T p = v * (1.0 - s), q = v * (1.0 - s * f), t = v * (1.0 - s * (1.0 - f));
        if (sector == 0.0) out = {v, t, p};
        else if (sector == 1.0) out = {q, v, p};
        else if (sector == 2.0) out = {p, v, t};
        else if (sector == 3.0) out = {p, q, v};
        else if (sector == 4.0) out = {t, p, v};
        else out = {v, p, q};
    }
    for (std::size_t i = 0; i < 3; ++i) out[i] = maxOf(fac * out[i] + (1.0 - fac) * rgb[i], T(0.0));
    return out;
}


NodeDef colorNode(std::string type, std::string title, std::string description) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Color;
    d.description = std::move(description);
    return d;
}

}  // namespace

void addColorNodes(std::vector<NodeDef>& lib) {
    {
        NodeDef d = colorNode("mix_color", "Mix colour",
                              "Blender's Mix (colour): blends b over a by the factor with a blend mode (Cycles' formulas)");
        d.inputs = {constantFallback("fac", PinType::Float, {0.5, 0.0, 0.0}, "Factor (unlinked: ½)"),
                    colorInput("a", {0.5, 0.5, 0.5}, "First colour"),
                    colorInput("b", {0.5, 0.5, 0.5}, "Second colour")};
        d.outputs = {colorOutput("result", "The blended colour")};
        d.params = {enumParam("blend_type", 0,
                              {"mix", "darken", "multiply", "lighten", "screen", "add", "subtract", "difference", "overlay", "soft_light"},
                              "How b is blended over a"),
                    enumParam("clamp_factor", 1, {"off", "on"}, "Clamp the factor to [0, 1]"),
                    enumParam("clamp_result", 0, {"off", "on"}, "Clamp the result to [0, 1]")};
        const InputHandle facIn = inputHandle(d, "fac"), aIn = inputHandle(d, "a"), bIn = inputHandle(d, "b");
        const ParamHandle mode = paramHandle(d.params, "blend_type"), clampFactor = paramHandle(d.params, "clamp_factor"),
                          clampResult = paramHandle(d.params, "clamp_result");
        auto read = [=](Params p) { return MixParams{intOf(p, mode), intOf(p, clampFactor) != 0, intOf(p, clampResult) != 0}; };
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            const V3<double> r = mixColor(in(c, facIn)[0], vin(c, aIn), vin(c, bIn), read(c.params));
            o[0] = Value::vec3(r[0], r[1], r[2]);
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            const MixParams m = read(c.values.params);
            for (std::size_t k = 0; k < c.count(); ++k) {
                const V3<Dual> r = mixColor(fin(c, facIn, k), vin(c, aIn, k), vin(c, bIn, k), m);
                o[k] = Value::vec3(r[0].d, r[1].d, r[2].d);
            }
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const MixParams m = read(c.params);
            const ValueBounds &fac = in(c, facIn), &a = in(c, aIn), &b = in(c, bIn);
            const Interval t = m.clampFactor ? (fac[0].bounded() ? interval::clamp(fac[0], 0.0, 1.0) : Interval::entire()) : fac[0];
            o[0].type = PinType::Vec3;
            for (int i = 0; i < 3; ++i) {
                Interval r = blendBounds(m.mode, a[i], b[i], t);
                if (m.clampResult) r = r.bounded() ? interval::clamp(r, 0.0, 1.0) : Interval::entire();
                o[0][i] = r;
            }
            // Every mode is a polynomial of degree ≤ 3 in (t, a, b) with max/min/abs: its slope is
            // bounded by sums of products of the inputs' magnitudes (a generous common bound).
            const double ta = m.clampFactor ? 1.0 : fac.magnitude(), ma = a.magnitude(), mb = b.magnitude();
            const double big = 1.0 + ta + ma + mb;
            o[0].rate = rateProduct(3.0 * big * big, a.rate + b.rate) + rateProduct(3.0 * big * big * std::sqrt(3.0), fac.rate);
            o[0].frequency = fac.frequency + a.frequency + b.frequency;
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = colorNode("hsv", "Hue/saturation/value",
                              "Blender's Hue/Saturation/Value: shifts the hue, scales saturation and value, mixed with the input by fac");
        d.inputs = {colorInput("color", {0.8, 0.8, 0.8}, "Colour to adjust"),
                    constantFallback("fac", PinType::Float, {1.0, 0.0, 0.0}, "Amount of the adjustment (unlinked: 1)")};
        d.outputs = {colorOutput("color", "The adjusted colour (negatives clamped to 0)")};
        d.params = {floatParam("hue", 0.5, 0.0, 1.0, "Hue shift: 0.5 keeps the hue, 0 and 1 turn it half around"),
                    floatParam("saturation", 1.0, 0.0, 10.0, "Saturation factor (the result is clamped to [0, 1])"),
                    floatParam("value", 1.0, 0.0, 100.0, "Value (brightness) factor")};
        const InputHandle colorIn = inputHandle(d, "color"), facIn = inputHandle(d, "fac");
        const ParamHandle hue = paramHandle(d.params, "hue"), saturation = paramHandle(d.params, "saturation"),
                          value = paramHandle(d.params, "value");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            const V3<double> r =
                hsvAdjust(vin(c, colorIn), in(c, facIn)[0], num(c.params, hue), num(c.params, saturation), num(c.params, value));
            o[0] = Value::vec3(r[0], r[1], r[2]);
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) {
                const V3<Dual> r = hsvAdjust(vin(c, colorIn, k), fin(c, facIn, k), num(c.values.params, hue),
                                             num(c.values.params, saturation), num(c.values.params, value));
                o[k] = Value::vec3(r[0].d, r[1].d, r[2].d);
            }
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds &rgb = in(c, colorIn), &fac = in(c, facIn);
            o[0].type = PinType::Vec3;
            if (!rgb.bounded() || !fac.bounded()) {
                for (int i = 0; i < 3; ++i) o[0][i] = Interval::entire();
                o[0].rate = o[0].frequency = kInf;
                return;
            }
            // Each channel of hsv_to_rgb is v · (a factor in [0, 1]): between 0 and v = cmax · value.
            const Interval cmax = interval::max(rgb[0], interval::max(rgb[1], rgb[2]));
            const Interval v = cmax * P(num(c.params, value));
            const Interval adjusted = interval::hull(P(0.0), v);
            for (int i = 0; i < 3; ++i)
                o[0][i] = interval::max(fac[0] * adjusted + (P(1.0) - fac[0]) * rgb[i], P(0.0));
            // Not Lipschitz where the hue is undefined (grey) and sectors switch: no rate is claimed.
            o[0].rate = rgb.rate == 0.0 && fac.rate == 0.0 ? 0.0 : kInf;
            o[0].frequency = rgb.frequency + fac.frequency;
        };
        lib.push_back(std::move(d));
    }
}

}  // namespace relevo
