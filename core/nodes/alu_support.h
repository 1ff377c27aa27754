// Shared pieces of the cheap ALU node groups (shaping, vector math, pattern, colour): a dual number
// so that one templated formula gives both a node's value (double) and its exact derivative along one
// tangent (Dual), and interval helpers for their bounds rules.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>

#include "core/bounds.h"
#include "core/interval.h"
#include "core/node_builders.h"
#include "core/node_def.h"

namespace relevo::alu {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// A value with its derivative along one tangent. Branches (min, max, floor, comparisons) follow the
// value, so the derivative is the one of the branch evaluate() takes: at a tie the side that the
// double formula picks, which the GLSL twin picks too.
struct Dual {
    double v = 0.0;
    double d = 0.0;
    Dual() = default;
    constexpr Dual(double value, double derivative = 0.0) : v(value), d(derivative) {}
};
inline Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
inline Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
inline Dual operator-(Dual a) { return {-a.v, -a.d}; }
inline Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
inline Dual operator/(Dual a, Dual b) {
    const double q = a.v / b.v;
    return {q, (a.d - q * b.d) / b.v};
}
inline Dual operator+(Dual a, double b) { return {a.v + b, a.d}; }
inline Dual operator+(double a, Dual b) { return {a + b.v, b.d}; }
inline Dual operator-(Dual a, double b) { return {a.v - b, a.d}; }
inline Dual operator-(double a, Dual b) { return {a - b.v, -b.d}; }
inline Dual operator*(Dual a, double b) { return {a.v * b, a.d * b}; }
inline Dual operator*(double a, Dual b) { return {a * b.v, a * b.d}; }
inline Dual operator/(Dual a, double b) { return {a.v / b, a.d / b}; }

inline double val(double x) { return x; }
inline double val(Dual x) { return x.v; }
inline double floorOf(double x) { return std::floor(x); }
inline Dual floorOf(Dual x) { return {std::floor(x.v), 0.0}; }
// |x| with the derivative's sign of x ≥ 0 at 0 (as the abs node's signOf).
inline double absOf(double x) { return std::abs(x); }
inline Dual absOf(Dual x) { return x.v < 0.0 ? -x : Dual{std::abs(x.v), x.d}; }
// std::min / std::max (the first argument at a tie, by value).
inline double minOf(double a, double b) { return std::min(a, b); }
inline Dual minOf(Dual a, Dual b) { return b.v < a.v ? b : a; }
inline double maxOf(double a, double b) { return std::max(a, b); }
inline Dual maxOf(Dual a, Dual b) { return a.v < b.v ? b : a; }
template <typename T>
T clampOf(T x, double lo, double hi) { return minOf(maxOf(x, T(lo)), T(hi)); }
inline double sqrtOf(double x) { return std::sqrt(x); }
// √x; its derivative at 0 is taken as 0 (the length of a zero vector does not move to first order
// along a direction of its own, and no other choice is finite).
inline Dual sqrtOf(Dual x) {
    const double s = std::sqrt(x.v);
    return {s, s > 0.0 ? x.d / (2.0 * s) : 0.0};
}
inline double sinOf(double x) { return std::sin(x); }
inline Dual sinOf(Dual x) { return {std::sin(x.v), std::cos(x.v) * x.d}; }
inline double cosOf(double x) { return std::cos(x); }
inline Dual cosOf(Dual x) { return {std::cos(x.v), -std::sin(x.v) * x.d}; }
inline double atan2Of(double y, double x) { return std::atan2(y, x); }
// atan2; at the origin the derivative is taken as 0.
inline Dual atan2Of(Dual y, Dual x) {
    const double r2 = x.v * x.v + y.v * y.v;
    return {std::atan2(y.v, x.v), r2 > 0.0 ? (x.v * y.d - y.v * x.d) / r2 : 0.0};
}

// t²(3 − 2t) of t clamped to [0, 1]: GLSL's smoothstep on a unit interval, any argument.
template <typename T>
T unitSmoothstep(T t) {
    const T u = clampOf(t, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
}
// smoothstep(edge0, edge1, x) for edge0 ≠ edge1 in either order (falling when edge0 > edge1).
template <typename T>
T smoothstepOf(double edge0, double edge1, T x) { return unitSmoothstep((x - edge0) / (edge1 - edge0)); }

// A cell index: ⌊x⌋ held within ±2²⁹ (NaN gives 0), safe to convert to an int on both sides.
inline double cellOf(double x) {
    const double f = std::floor(x);
    return f >= -536870912.0 && f <= 536870912.0 ? f : (f > 0 ? 536870912.0 : f < 0 ? -536870912.0 : 0.0);
}

// A 32-bit integer hash of a 2D cell, the same in shaders/lib/alu.glsl: a value in [0, 1].
inline double cellHash(double i, double j) {
    auto u = [](double x) { return static_cast<std::uint32_t>(static_cast<std::int32_t>(x)); };
    std::uint32_t h = u(i) * 0x8da6b343u ^ u(j) * 0xd8163841u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return double(h & 0xffffffu) / 16777215.0;
}

// Interval helpers.
inline Interval widen(const Interval& x, double absolute, int ulps) {
    const Interval w = interval::widenUlps(x, ulps);
    return {w.lo - absolute, w.hi + absolute};
}
inline Interval unitInterval() { return {0.0, 1.0}; }
inline Interval hullOf(double a, double b) { return {std::min(a, b), std::max(a, b)}; }

// Bounds of f over x for f monotone (either way) on the whole line, evaluated at the ends with the
// evaluator's own formula: IEEE rounding is monotone, so a formula of monotone operations stays
// monotone; `ulps` widens formulas that are not (a polynomial like t²(3 − 2t)). `range` bounds every
// value f gives (entire when none is known); an unbounded x gives entire (it may be NaN).
template <typename F>
Interval monotoneBounds(const Interval& x, F f, int ulps, const Interval& range) {
    if (!x.bounded()) return Interval::entire();
    Interval r = hullOf(f(x.lo), f(x.hi));
    if (ulps > 0) r = interval::widenUlps(r, ulps);
    return range.bounded() ? interval::intersect(r, range) : r;
}

// Per-component bounds of a generic value.
template <typename F>
ValueBounds componentBounds(const ValueBounds& x, F f) {
    ValueBounds o;
    o.type = x.type;
    for (int i = 0; i < dimension(x.type); ++i) o[i] = f(x[i]);
    return o;
}

// Whether an interval crosses a jump of a function that jumps at the integers (floor, fract).
inline bool crossesInteger(const Interval& x) { return !x.bounded() || std::floor(x.lo) != std::floor(x.hi); }

// A node's vec3 and float inputs as values or as duals along tangent k (handles: core/node_builders.h).
using node_builders::InputHandle;
using node_builders::Params;
template <typename T>
using V3 = std::array<T, 3>;
inline V3<double> vin(const NodeEvalContext& c, InputHandle i) {
    const Value& v = node_builders::in(c, i);
    return {v[0], v[1], v[2]};
}
inline V3<Dual> vin(const NodeTangentContext& c, InputHandle i, std::size_t k) {
    const Value& v = node_builders::in(c.values, i);
    const Value& d = node_builders::inputTangent(c, i, k);
    return {Dual(v[0], d[0]), Dual(v[1], d[1]), Dual(v[2], d[2])};
}
inline Dual fin(const NodeTangentContext& c, InputHandle i, std::size_t k) {
    return {node_builders::in(c.values, i)[0], node_builders::inputTangent(c, i, k)[0]};
}

}  // namespace relevo::alu
