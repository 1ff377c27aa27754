// IEEE-faithful interval operations; see interval.h for why computing each end with the evaluator's
// own operation is sound.
#include "core/interval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace relevo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An interval whose ends came out NaN (never from bounded inputs, but cheap to rule out) knows nothing.
Interval checked(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi) || lo > hi) return Interval::entire();
    return {lo, hi};
}

bool bothBounded(const Interval& a, const Interval& b) { return a.bounded() && b.bounded(); }

}  // namespace

Interval Interval::point(double x) { return std::isfinite(x) ? Interval{x, x} : entire(); }
Interval Interval::entire() { return {-kInf, kInf}; }
bool Interval::bounded() const { return std::isfinite(lo) && std::isfinite(hi) && lo <= hi; }
bool Interval::admits(double x) const { return !bounded() || (x >= lo && x <= hi); }
double Interval::width() const { return bounded() ? hi - lo : kInf; }
double Interval::magnitude() const { return bounded() ? std::max(std::abs(lo), std::abs(hi)) : kInf; }

Interval operator+(const Interval& a, const Interval& b) {
    if (!bothBounded(a, b)) return Interval::entire();
    return checked(a.lo + b.lo, a.hi + b.hi);
}

Interval operator-(const Interval& a, const Interval& b) {
    if (!bothBounded(a, b)) return Interval::entire();
    return checked(a.lo - b.hi, a.hi - b.lo);
}

Interval operator*(const Interval& a, const Interval& b) {
    if (!bothBounded(a, b)) return Interval::entire();
    // The extremes of a bilinear function over a box sit at its corners.
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return checked(*std::min_element(p, p + 4), *std::max_element(p, p + 4));
}

Interval operator/(const Interval& a, const Interval& b) {
    if (!bothBounded(a, b) || (b.lo <= 0.0 && b.hi >= 0.0)) return Interval::entire();
    // b keeps one sign, so a / b is monotone in each argument and the extremes are at the corners.
    const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    return checked(*std::min_element(q, q + 4), *std::max_element(q, q + 4));
}

namespace interval {

Interval hull(const Interval& a, const Interval& b) {
    if (!bothBounded(a, b)) return Interval::entire();
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

Interval intersect(const Interval& a, const Interval& b) {
    if (!a.bounded()) return b;
    if (!b.bounded()) return a;
    const double lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
    // Two sound bounds of one value always overlap; keep the first if rounding ever said otherwise.
    return lo <= hi ? Interval{lo, hi} : a;
}

Interval min(const Interval& a, const Interval& b) {
    // std::min(a, b) with a NaN b returns a: no claim is possible when either may be NaN.
    if (!bothBounded(a, b)) return Interval::entire();
    return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
}

Interval max(const Interval& a, const Interval& b) {
    if (!bothBounded(a, b)) return Interval::entire();
    return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
}

Interval abs(const Interval& x) {
    if (!x.bounded()) return Interval::entire();
    if (x.lo >= 0.0) return x;
    if (x.hi <= 0.0) return {-x.hi, -x.lo};
    return {0.0, std::max(-x.lo, x.hi)};
}

Interval square(const Interval& x) {
    if (!x.bounded()) return Interval::entire();
    const Interval m = abs(x);
    return checked(m.lo * m.lo, m.hi * m.hi);
}

Interval powPositivePart(const Interval& x, double exponent) {
    if (!x.bounded() || !(exponent > 0.0)) return Interval::entire();
    // pow(·, e > 0) is increasing on [0, ∞); glibc's pow is faithful (< 1 ulp), so widen.
    const double lo = std::max(x.lo, 0.0), hi = std::max(x.hi, 0.0);
    const Interval r = widenUlps(checked(std::pow(lo, exponent), std::pow(hi, exponent)), 2);
    return {std::max(r.lo, 0.0), r.hi};
}

Interval sin(const Interval& x) {
    if (!x.bounded()) return Interval::entire();
    constexpr double kTwoPi = 2.0 * std::numbers::pi, kHalfPi = 0.5 * std::numbers::pi;
    const double size = std::max(std::abs(x.lo), std::abs(x.hi));
    // Far from 0 the doubles are too sparse to locate the extrema safely; and 2π covers a period.
    if (size > 1e12 || x.hi - x.lo >= kTwoPi) return {-1.0, 1.0};
    // Whether x holds a point c + 2πk. The slack is far above the rounding of the k computation,
    // so an extremum just outside x may be counted (wider, still sound) but one inside never missed.
    const double slack = 1e-9 * std::max(1.0, size);
    auto holds = [&](double c) {
        const double k = std::ceil((x.lo - slack - c) / kTwoPi);
        return c + kTwoPi * k <= x.hi + slack;
    };
    const double a = std::sin(x.lo), b = std::sin(x.hi);
    // Between extrema sin is monotone: the ends bound it, up to the ulp std::sin may be off by.
    const Interval ends = widenUlps({std::min(a, b), std::max(a, b)}, 2);
    return {holds(-kHalfPi) ? -1.0 : std::max(ends.lo, -1.0), holds(kHalfPi) ? 1.0 : std::min(ends.hi, 1.0)};
}

Interval clamp(const Interval& x, double lo, double hi) {
    if (!x.bounded()) return Interval::entire();  // std::max(NaN, lo) is NaN, and so is the clamp
    // Monotone in x (also when lo > hi, where the result is hi throughout).
    return {std::min(std::max(x.lo, lo), hi), std::min(std::max(x.hi, lo), hi)};
}

Interval mix(const Interval& a, const Interval& b, const Interval& t) {
    const Interval one = Interval::point(1.0);
    const Interval direct = a * (one - t) + b * t;
    if (!direct.bounded() || t.lo < 0.0 || t.hi > 1.0) return direct;
    // For t in [0, 1] the exact blend lies between a and b; the evaluator's three roundings move it
    // by at most 3u·max(|a|, |b|) (u = 2⁻⁵³) plus underflow, so this slack keeps the hull sound.
    const Interval h = hull(a, b);
    const double slack = 4.5e-16 * h.magnitude() + 1e-300;
    return intersect(direct, {h.lo - slack, h.hi + slack});
}

Interval remap(const Interval& x, double inMin, double inMax, double outMin, double outMax) {
    // The evaluator's order: outMin + ((x − inMin) · (outMax − outMin)) / (inMax − inMin).
    return Interval::point(outMin) +
           ((x - Interval::point(inMin)) * Interval::point(outMax - outMin)) / Interval::point(inMax - inMin);
}

Interval widenUlps(const Interval& x, int ulps) {
    if (!x.bounded()) return Interval::entire();
    Interval r = x;
    for (int i = 0; i < ulps; ++i) {
        r.lo = std::nextafter(r.lo, -kInf);
        r.hi = std::nextafter(r.hi, kInf);
    }
    return r;
}

}  // namespace interval
}  // namespace relevo
