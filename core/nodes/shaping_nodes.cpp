// Shaping node types (core/nodes/node_groups.h): smoothstep, step, fract, floor, modulo, terrace and
// map_range, componentwise over the generic type. Each formula is written once as a template
// (core/nodes/alu_support.h): evaluate() runs it on doubles, tangent() on dual numbers, so the
// derivative is exactly the one of the branch the value took. GLSL twins: shaders/nodes/<type>.glsl.
#include "core/node_builders.h"
#include "core/nodes/alu_support.h"
#include "core/nodes/node_groups.h"

namespace relevo {

using namespace node_builders;
using namespace alu;

namespace {


// How far the rounded smoothstep polynomials (values in [0, 1]) can stray from a monotone function.
constexpr double kSmoothSlack = 64.0 * std::numeric_limits<double>::epsilon();  // Horner over terms up to 15: ~30 ulps
// What they give: [0, 1], rounding included (t³(6t² − 15t + 10) may round past 1 near t = 1).
Interval smoothRange() { return {-kSmoothSlack, 1.0 + kSmoothSlack}; }

// A componentwise node y = op(x, params) over the generic type; op is a generic callable taking
// double or Dual. bounds(x interval, params) bounds one component; rate(x bounds, params) its
// Lipschitz factor (inf for a jump, 0 for a constant).
template <typename Op, typename Bounds, typename Rate>
NodeDef shapingNode(std::string type, std::string title, std::string description, std::string inputName,
                    std::vector<ParamDef> params, Op op, Bounds bounds, Rate rate) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Math;
    d.description = std::move(description);
    d.inputs = {genericIn(inputName, "Input (componentwise)")};
    d.outputs = {genericOut()};
    d.params = std::move(params);
    const InputHandle input = inputHandle(d, inputName);
    d.evaluate = componentwise([op, input](const NodeEvalContext& c, int i) { return op(in(c, input)[i], c.params); });
    d.tangent = componentwiseTangent([op, input](const NodeTangentContext& c, int i, std::size_t k) {
        return op(Dual(in(c.values, input)[i], inputTangent(c, input, k)[i]), c.values.params).d;
    });
    d.bounds = [bounds, rate, input](const NodeBoundsContext& c, std::span<ValueBounds> o) {
        const ValueBounds& x = in(c, input);
        o[0] = componentBounds(x, [&](const Interval& xi) { return bounds(xi, c.params); });
        o[0].rate = rate(x, c.params);
        o[0].frequency = x.frequency;
    };
    return d;
}

// The rate of a piecewise-constant function of x: 0 where x stays within one piece (or is constant).
double piecewiseConstantRate(const ValueBounds& x, bool crossesJump) { return crossesJump && x.rate > 0.0 ? kInf : 0.0; }
bool anyComponent(const ValueBounds& x, auto test) {
    for (int i = 0; i < dimension(x.type); ++i)
        if (test(x[i])) return true;
    return false;
}

// Floored modulo x − d ⌊x / d⌋ (GLSL's mod): in [0, d) for d > 0, (d, 0] for d < 0, up to rounding.
template <typename T>
T flooredMod(T x, double d) { return x - d * floorOf(x / d); }

// Terrace: x · steps in unit steps; each step is flat for the first (1 − smoothness) of its width and
// rises by a smoothstep over the rest, so the value is continuous (C¹) for smoothness > 0 and a
// staircase ⌊x · steps⌋ / steps for smoothness 0.
template <typename T>
T terrace(T x, double steps, double smoothness) {
    const T k = x * steps;
    const T base = floorOf(k);
    if (smoothness <= 0.0) return base / steps;
    const T f = k - base;
    return (base + unitSmoothstep((f - (1.0 - smoothness)) / smoothness)) / steps;
}

// Blender's Map Range (float): interpolation 0 linear, 1 stepped, 2 smoothstep, 3 smootherstep;
// clamp (linear and stepped only, as in Blender) to the to-range.
enum MapInterpolation { kLinear = 0, kStepped = 1, kSmoothstep = 2, kSmootherstep = 3 };
struct MapRangeParams {
    double fromMin, fromMax, toMin, toMax, steps;
    int interpolation;
    bool clamp;
};
template <typename T>
T mapRange(T x, const MapRangeParams& m) {
    T factor = (x - m.fromMin) / (m.fromMax - m.fromMin);
    if (m.interpolation == kStepped) {
        factor = m.steps > 0.0 ? floorOf(factor * (m.steps + 1.0)) / m.steps : T(0.0);
    } else if (m.interpolation == kSmoothstep) {
        factor = unitSmoothstep(factor);
    } else if (m.interpolation == kSmootherstep) {
        const T t = clampOf(factor, 0.0, 1.0);
        factor = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
    }
    T result = m.toMin + factor * (m.toMax - m.toMin);
    if (m.clamp && (m.interpolation == kLinear || m.interpolation == kStepped))
        result = clampOf(result, std::min(m.toMin, m.toMax), std::max(m.toMin, m.toMax));
    return result;
}

}  // namespace

void addShapingNodes(std::vector<NodeDef>& lib) {
    {
        std::vector<ParamDef> params = {floatParam("edge0", 0.0, -1e6, 1e6, "Input where the output starts to leave 0"),
                                        floatParam("edge1", 1.0, -1e6, 1e6, "Input where the output reaches 1")};
        const ParamHandle e0 = paramHandle(params, "edge0"), e1 = paramHandle(params, "edge1");
        auto op = [e0, e1](auto x, Params p) { return smoothstepOf(num(p, e0), num(p, e1), x); };
        lib.push_back(shapingNode(
            "smoothstep", "Smooth step",
            "Hermite step t²(3 − 2t), t = clamp((x − edge0) / (edge1 − edge0), 0, 1); edge0 > edge1 gives a falling step", "x",
            std::move(params), op,
            [op](const Interval& x, Params p) {
                // t is monotone in x; the polynomial t²(3 − 2t) is within a few ulps of 1 of a monotone one.
                const Interval r = monotoneBounds(x, [&](double v) { return op(v, p); }, 0, Interval::entire());
                return r.bounded() ? interval::intersect(widen(r, kSmoothSlack, 0), smoothRange()) : r;
            },
            [e0, e1](const ValueBounds& x, Params p) {
                return rateProduct(1.5 / std::abs(num(p, e1) - num(p, e0)), x.rate);
            }));
        lib.back().checkParams = [e0, e1](Params p, std::vector<std::string>& problems) {
            if (num(p, e0) == num(p, e1))
                problems.push_back("smoothstep needs edge0 ≠ edge1 (both are " + formatNumber(num(p, e0)) + ")");
        };
    }
    {
        std::vector<ParamDef> params = {floatParam("edge", 0.5, -1e6, 1e6, "Inputs below it give 0, the others 1")};
        const ParamHandle edge = paramHandle(params, "edge");
        // GLSL's step(edge, x): 0 for x < edge, 1 from edge on. Derivative 0 (at the edge: the side above).
        auto op = [edge](auto x, Params p) {
            using T = decltype(x);
            return val(x) < num(p, edge) ? T(0.0) : T(1.0);
        };
        lib.push_back(shapingNode(
            "step", "Step", "0 where x < edge, else 1 (GLSL step(edge, x))", "x", std::move(params), op,
            [op](const Interval& x, Params p) { return monotoneBounds(x, [&](double v) { return op(v, p); }, 0, unitInterval()); },
            [edge](const ValueBounds& x, Params p) {
                const double e = num(p, edge);
                return piecewiseConstantRate(x, anyComponent(x, [e](const Interval& i) { return !i.bounded() || (i.lo < e && i.hi >= e); }));
            }));
    }
    {
        auto op = [](auto x, Params) { return x - floorOf(x); };
        lib.push_back(shapingNode(
            "fract", "Fraction", "x − ⌊x⌋, in [0, 1) (GLSL fract); the derivative is x's, away from the jumps at integers", "x", {},
            op,
            [op](const Interval& x, Params p) {
                if (!x.bounded()) return Interval::entire();
                // Within one unit cell fract is x − ⌊lo⌋, monotone; across cells anything in [0, 1]
                // (x − ⌊x⌋ of a tiny negative x rounds to 1).
                if (!crossesInteger(x)) return hullOf(op(x.lo, p), op(x.hi, p));
                return unitInterval();
            },
            [](const ValueBounds& x, Params) { return anyComponent(x, crossesInteger) && x.rate > 0.0 ? kInf : x.rate; }));
    }
    {
        auto op = [](auto x, Params) { return floorOf(x); };
        lib.push_back(shapingNode(
            "floor", "Floor", "⌊x⌋, the largest integer ≤ x; derivative 0 (the steps are at the integers)", "x", {}, op,
            [op](const Interval& x, Params p) { return monotoneBounds(x, [&](double v) { return op(v, p); }, 0, Interval::entire()); },
            [](const ValueBounds& x, Params) { return piecewiseConstantRate(x, anyComponent(x, crossesInteger)); }));
    }
    {
        std::vector<ParamDef> params = {floatParam("divisor", 1.0, -1e6, 1e6, "The period d (not 0); the result has d's sign")};
        const ParamHandle divisor = paramHandle(params, "divisor");
        auto op = [divisor](auto x, Params p) { return flooredMod(x, num(p, divisor)); };
        auto crosses = [divisor](const Interval& x, Params p) {
            const double d = num(p, divisor);
            return !x.bounded() || std::floor(x.lo / d) != std::floor(x.hi / d);
        };
        lib.push_back(shapingNode(
            "modulo", "Modulo (floored)", "x − d · ⌊x / d⌋ (GLSL mod, Blender's floored modulo): in [0, d) for d > 0", "x",
            std::move(params), op,
            [op, crosses, divisor](const Interval& x, Params p) {
                if (!x.bounded()) return Interval::entire();
                const double d = num(p, divisor);
                // One period: x − d·n with n fixed, monotone. Across periods: the period, widened by
                // the rounding of x / d, its floor's product and the difference (a few ulps of |x|).
                if (!crosses(x, p)) return widen(hullOf(op(x.lo, p), op(x.hi, p)), 0.0, 2);
                const double slack = 8.0 * std::numeric_limits<double>::epsilon() * (x.magnitude() + std::abs(d));
                return Interval{std::min(0.0, d) - slack, std::max(0.0, d) + slack};
            },
            [crosses](const ValueBounds& x, Params p) {
                return anyComponent(x, [&](const Interval& i) { return crosses(i, p); }) && x.rate > 0.0 ? kInf : x.rate;
            }));
        lib.back().checkParams = [divisor](Params p, std::vector<std::string>& problems) {
            if (num(p, divisor) == 0.0) problems.push_back("modulo needs a divisor ≠ 0");
        };
    }
    {
        std::vector<ParamDef> params = {intParam("steps", 4, 1, 1000, "Terraces per unit of x"),
                                        floatParam("smoothness", 0.3, 0.0, 1.0,
                                                   "Part of each terrace that rises smoothly to the next (0: a staircase)")};
        const ParamHandle steps = paramHandle(params, "steps"), smoothness = paramHandle(params, "smoothness");
        auto op = [steps, smoothness](auto x, Params p) { return terrace(x, double(intOf(p, steps)), num(p, smoothness)); };
        lib.push_back(shapingNode(
            "terrace", "Terrace",
            "Flat terraces of height 1 / steps joined by smooth (smoothstep) risers over the last `smoothness` of each; "
            "non-decreasing, continuous for smoothness > 0",
            "x", std::move(params), op,
            [op](const Interval& x, Params p) {
                // Non-decreasing; the smoothstep polynomial and the rounding of k − ⌊k⌋ need a few ulps.
                const Interval r = monotoneBounds(x, [&](double v) { return op(v, p); }, 8, Interval::entire());
                return r.bounded() ? widen(r, kSmoothSlack, 0) : r;
            },
            [steps, smoothness](const ValueBounds& x, Params p) {
                const double s = num(p, smoothness);
                if (s <= 0.0) return piecewiseConstantRate(x, anyComponent(x, [&](const Interval& i) {
                    return !i.bounded() || std::floor(i.lo * intOf(p, steps)) != std::floor(i.hi * intOf(p, steps));
                }));
                return rateProduct(1.5 / s, x.rate);
            }));
    }
    {
        std::vector<ParamDef> params = {
            floatParam("from_min", 0.0, -1e6, 1e6, "Input mapped to to_min"),
            floatParam("from_max", 1.0, -1e6, 1e6, "Input mapped to to_max"),
            floatParam("to_min", 0.0, -1e6, 1e6, "Output for from_min"),
            floatParam("to_max", 1.0, -1e6, 1e6, "Output for from_max"),
            enumParam("interpolation_type", 0, {"linear", "stepped", "smoothstep", "smootherstep"},
                      "How the factor (x − from_min) / (from_max − from_min) is shaped"),
            floatParam("steps", 4.0, 0.0, 1000.0, "Stepped: ⌊factor · (steps + 1)⌋ / steps (0: the factor is 0)"),
            enumParam("clamp", 1, {"off", "on"}, "Linear and stepped: clamp the result to the to-range")};
        const ParamHandle fromMin = paramHandle(params, "from_min"), fromMax = paramHandle(params, "from_max"),
                          toMin = paramHandle(params, "to_min"), toMax = paramHandle(params, "to_max"),
                          interpolation = paramHandle(params, "interpolation_type"), stepCount = paramHandle(params, "steps"),
                          clamp = paramHandle(params, "clamp");
        auto read = [=](Params p) {
            return MapRangeParams{num(p, fromMin), num(p, fromMax), num(p, toMin), num(p, toMax),
                                  num(p, stepCount), intOf(p, interpolation), intOf(p, clamp) != 0};
        };
        auto op = [read](auto x, Params p) { return mapRange(x, read(p)); };
        lib.push_back(shapingNode(
            "map_range", "Map range",
            "Blender's Map Range: from [from_min, from_max] to [to_min, to_max], linear, stepped, smoothstep or smootherstep",
            "value", std::move(params), op,
            [read](const Interval& x, Params p) {
                const MapRangeParams m = read(p);
                if (!x.bounded()) return Interval::entire();  // NaN may come in (and pass the clamp)
                // The factor, monotone in x in every mode (the smooth polynomials up to kSmoothSlack),
                // then the evaluator's to_min + factor · (to_max − to_min) and clamp in interval arithmetic.
                MapRangeParams unit = m;
                unit.toMin = 0.0;
                unit.toMax = 1.0;
                unit.clamp = false;
                Interval factor = hullOf(mapRange(x.lo, unit), mapRange(x.hi, unit));
                if (m.interpolation == kSmoothstep || m.interpolation == kSmootherstep)
                    factor = interval::intersect(widen(factor, kSmoothSlack, 0), smoothRange());
                Interval r = Interval::point(m.toMin) + factor * (Interval::point(m.toMax) - Interval::point(m.toMin));
                if (m.clamp && m.interpolation <= kStepped)
                    r = r.bounded() ? interval::clamp(r, std::min(m.toMin, m.toMax), std::max(m.toMin, m.toMax)) : hullOf(m.toMin, m.toMax);
                return r;
            },
            [read](const ValueBounds& x, Params p) {
                const MapRangeParams m = read(p);
                const double slope = std::abs((m.toMax - m.toMin) / (m.fromMax - m.fromMin));
                if (m.interpolation == kStepped) {
                    return piecewiseConstantRate(x, anyComponent(x, [&](const Interval& i) {
                        return !i.bounded() || mapRange(i.lo, m) != mapRange(i.hi, m);
                    }));
                }
                const double shape = m.interpolation == kSmoothstep ? 1.5 : m.interpolation == kSmootherstep ? 1.875 : 1.0;
                return rateProduct(shape * slope, x.rate);
            }));
        lib.back().checkParams = [fromMin, fromMax](Params p, std::vector<std::string>& problems) {
            if (num(p, fromMin) == num(p, fromMax))
                problems.push_back("map_range needs from_min ≠ from_max (both are " + formatNumber(num(p, fromMin)) + ")");
        };
    }
}

}  // namespace relevo
