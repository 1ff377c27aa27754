// The bounds rules of the input, math, vector and image nodes; each bounds the evaluator's formula
// for that node in its own operation order (interval.h says why that makes them sound).
#include "core/bounds_rules.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace relevo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bounds of a value of the given type whose component i is f(i); rate and frequency 0 until set.
template <typename F>
ValueBounds perComponent(PinType type, F f) {
    ValueBounds o;
    o.type = type;
    for (int i = 0; i < dimension(type); ++i) o[i] = f(i);
    return o;
}

// The smallest |x| the components can take (0 when one may be 0).
double smallestMagnitude(const ValueBounds& v) {
    double m = kInf;
    for (int i = 0; i < dimension(v.type); ++i) {
        const Interval& x = v[i];
        m = std::min(m, x.lo > 0.0 ? x.lo : x.hi < 0.0 ? -x.hi : 0.0);
    }
    return m;
}

// Rate of a componentwise min or max: each component changes by at most the larger of the two
// changes, so for vectors the two rates add in quadrature.
double eitherRate(const ValueBounds& a, const ValueBounds& b) {
    return dimension(a.type) <= 1 ? std::max(a.rate, b.rate) : std::hypot(a.rate, b.rate);
}

}  // namespace

ValueBounds surfaceInputBounds(PinType type, const Interval* components, double rate) {
    ValueBounds o = perComponent(type, [&](int i) { return components[i]; });
    o.rate = rate;
    return o;
}

ValueBounds addBounds(const ValueBounds& a, const ValueBounds& b) {
    ValueBounds o = perComponent(a.type, [&](int i) { return a[i] + b[i]; });
    o.rate = a.rate + b.rate;
    o.frequency = std::max(a.frequency, b.frequency);
    return o;
}

ValueBounds subtractBounds(const ValueBounds& a, const ValueBounds& b) {
    ValueBounds o = perComponent(a.type, [&](int i) { return a[i] - b[i]; });
    o.rate = a.rate + b.rate;
    o.frequency = std::max(a.frequency, b.frequency);
    return o;
}

ValueBounds multiplyBounds(const ValueBounds& a, const ValueBounds& b) {
    ValueBounds o = perComponent(a.type, [&](int i) { return a[i] * b[i]; });
    o.rate = rateProduct(a.magnitude(), b.rate) + rateProduct(b.magnitude(), a.rate);
    // A product's spectrum holds the sums of its factors' frequencies.
    o.frequency = a.frequency + b.frequency;
    return o;
}

ValueBounds divideBounds(const ValueBounds& a, const ValueBounds& b) {
    ValueBounds o = perComponent(a.type, [&](int i) { return a[i] / b[i]; });
    // d(a / b) = da / b − a db / b².
    const double m = smallestMagnitude(b), inv = m > 0.0 ? 1.0 / m : kInf;
    o.rate = rateProduct(inv, a.rate) + rateProduct(rateProduct(a.magnitude(), rateProduct(inv, inv)), b.rate);
    o.frequency = a.frequency + b.frequency;
    return o;
}

ValueBounds minBounds(const ValueBounds& a, const ValueBounds& b) {
    ValueBounds o = perComponent(a.type, [&](int i) { return interval::min(a[i], b[i]); });
    o.rate = eitherRate(a, b);
    o.frequency = std::max(a.frequency, b.frequency);
    return o;
}

ValueBounds maxBounds(const ValueBounds& a, const ValueBounds& b) {
    ValueBounds o = perComponent(a.type, [&](int i) { return interval::max(a[i], b[i]); });
    o.rate = eitherRate(a, b);
    o.frequency = std::max(a.frequency, b.frequency);
    return o;
}

ValueBounds mixBounds(const ValueBounds& a, const ValueBounds& b, const ValueBounds& t) {
    ValueBounds o = perComponent(a.type, [&](int i) { return interval::mix(a[i], b[i], t[i]); });
    // d(a (1 − t) + b t) = (1 − t) da + t db + (b − a) dt.
    double oneMinusT = 0.0, difference = 0.0;
    for (int i = 0; i < dimension(a.type); ++i) {
        oneMinusT = std::max(oneMinusT, (Interval::point(1.0) - t[i]).magnitude());
        difference = std::max(difference, (b[i] - a[i]).magnitude());
    }
    o.rate = rateProduct(oneMinusT, a.rate) + rateProduct(t.magnitude(), b.rate) + rateProduct(difference, t.rate);
    o.frequency = std::max(a.frequency, b.frequency) + t.frequency;
    return o;
}

ValueBounds clampBounds(const ValueBounds& x, double lo, double hi) {
    ValueBounds o = perComponent(x.type, [&](int i) { return interval::clamp(x[i], lo, hi); });
    o.rate = lo < hi ? x.rate : 0.0;  // min ≥ max: the constant max
    o.frequency = x.frequency;
    return o;
}

ValueBounds absBounds(const ValueBounds& x) {
    ValueBounds o = perComponent(x.type, [&](int i) { return interval::abs(x[i]); });
    o.rate = x.rate;
    o.frequency = x.frequency;
    return o;
}

ValueBounds powBounds(const ValueBounds& x, double e) {
    ValueBounds o = perComponent(x.type, [&](int i) { return interval::powPositivePart(x[i], e); });
    // The slope e · b^(e−1) of b ↦ b^e over the bases b = max(x, 0): largest at the top for e ≥ 1, at
    // the bottom for e < 1 (unbounded when the base reaches 0: √x has no Lipschitz constant there).
    double top = 0.0, bottom = kInf;
    for (int i = 0; i < dimension(x.type); ++i) {
        top = std::max(top, std::max(x[i].hi, 0.0));
        bottom = std::min(bottom, std::max(x[i].lo, 0.0));
    }
    const double slope = !x.bounded() ? kInf : top == 0.0 ? 0.0 : e >= 1.0 ? e * std::pow(top, e - 1.0)
                                                         : bottom > 0.0 ? e * std::pow(bottom, e - 1.0) : kInf;
    o.rate = rateProduct(slope, x.rate);
    // x^n holds the n-th harmonics of x.
    o.frequency = std::max(1.0, e) * x.frequency;
    return o;
}

ValueBounds sinBounds(const ValueBounds& x) {
    ValueBounds o = perComponent(x.type, [&](int i) { return interval::sin(x[i]); });
    o.rate = x.rate;  // |cos| ≤ 1
    // x changing by rate per unit turns the sine at rate / 2π cycles per unit, on top of x's own.
    o.frequency = x.frequency + x.rate / (2.0 * std::numbers::pi);
    return o;
}

ValueBounds remapBounds(const ValueBounds& x, double inMin, double inMax, double outMin, double outMax) {
    ValueBounds o = perComponent(x.type, [&](int i) { return interval::remap(x[i], inMin, inMax, outMin, outMax); });
    const double slope = inMax != inMin ? std::abs((outMax - outMin) / (inMax - inMin)) : kInf;
    o.rate = rateProduct(slope, x.rate);
    o.frequency = x.frequency;
    return o;
}

ValueBounds splitComponentBounds(const ValueBounds& v, int component) {
    ValueBounds x;
    x.c[0] = v[component];
    x.rate = v.rate;  // a component changes no faster than the vector
    x.frequency = v.frequency;
    return x;
}

ValueBounds combineBounds(const ValueBounds& x, const ValueBounds& y, const ValueBounds& z) {
    const ValueBounds* parts[3] = {&x, &y, &z};
    ValueBounds o = perComponent(PinType::Vec3, [&](int i) { return (*parts[i])[0]; });
    o.rate = std::hypot(x.rate, y.rate, z.rate);
    o.frequency = std::max({x.frequency, y.frequency, z.frequency});
    return o;
}

ValueBounds transformBounds(const ValueBounds& p, const std::array<double, 3>& scale, const std::array<double, 3>& translate) {
    // p · scale + translate per component, the evaluator's order.
    const auto k = [](int i) { return static_cast<std::size_t>(i); };
    ValueBounds o = perComponent(PinType::Vec3, [&](int i) {
        return p[i] * Interval::point(scale[k(i)]) + Interval::point(translate[k(i)]);
    });
    o.rate = rateProduct(std::max({std::abs(scale[0]), std::abs(scale[1]), std::abs(scale[2])}), p.rate);
    o.frequency = p.frequency;
    return o;
}

ValueBounds imageHeightBounds(const ValueBounds& uv, const std::array<double, 3>& tiling, int channel, const ImageBounds* image) {
    ValueBounds o;
    if (!image) {
        o.c[0] = Interval::entire();
        o.rate = o.frequency = kInf;
        return o;
    }
    const Interval range = image->channels[static_cast<std::size_t>(std::clamp(channel, 0, 3))];
    if (!range.bounded()) {
        o.c[0] = Interval::entire();
        o.rate = o.frequency = kInf;
        return o;
    }
    // The bilinear blend of texels in [lo, hi] (weights 1 − f and f, f exact) rounds by at most about
    // 7u of their magnitude (u = 2⁻⁵³), and a blend of values of one sign keeps that sign exactly.
    const double slack = 2e-15 * range.magnitude() + 1e-300;
    Interval value{range.lo >= 0.0 ? std::max(range.lo - slack, 0.0) : range.lo - slack,
                   range.hi <= 0.0 ? std::min(range.hi + slack, 0.0) : range.hi + slack};
    // ImageSampler samples a non-finite uv · tiling as 0.
    const bool finite = (uv[0] * Interval::point(tiling[0])).bounded() && (uv[1] * Interval::point(tiling[1])).bounded();
    if (!finite) value = interval::hull(value, Interval::point(0.0));
    o.c[0] = value;
    if (range.width() == 0.0 && finite) return o;  // a constant image
    // Bilinear filtering changes by at most (hi − lo) per texel: size · |tiling| texels per unit of uv.
    const double su = image->width * std::abs(tiling[0]), sv = image->height * std::abs(tiling[1]);
    o.rate = finite ? rateProduct(std::hypot(su, sv) * range.width(), uv.rate) : kInf;
    o.frequency = rateProduct(std::max(su, sv), uv.rate);
    return o;
}

}  // namespace relevo
