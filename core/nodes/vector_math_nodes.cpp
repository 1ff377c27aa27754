// Vector math node types (core/nodes/node_groups.h): dot_product, cross_product, length, distance,
// normalize, vector_scale and vector_rotate, on vec3s. Each formula is a template on double and Dual
// (core/nodes/alu_support.h): tangent() runs it once per tangent on dual numbers. GLSL twins:
// shaders/nodes/<type>.glsl.
#include "core/node_builders.h"
#include "core/nodes/alu_support.h"
#include "core/nodes/node_groups.h"

namespace relevo {

using namespace node_builders;
using namespace alu;

namespace {

template <typename T>
T dot3(const V3<T>& a, const V3<T>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
template <typename T>
V3<T> cross3(const V3<T>& a, const V3<T>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <typename T>
T length3(const V3<T>& a) { return sqrtOf(dot3(a, a)); }
template <typename T>
V3<T> sub3(const V3<T>& a, const V3<T>& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
// v / |v|, and 0 (with derivative 0) for the zero vector.
template <typename T>
V3<T> normalize3(const V3<T>& v) {
    const T l = length3(v);
    if (val(l) == 0.0) return {T(0.0), T(0.0), T(0.0)};
    return {v[0] / l, v[1] / l, v[2] / l};
}
// Rodrigues: v rotated by `angle` (radians, right-handed) about the unit axis k through `centre`.
template <typename T>
V3<T> rotate3(const V3<T>& v, const V3<T>& centre, const Vec3d& k, T angle) {
    const V3<T> p = sub3(v, centre);
    const V3<T> kk{T(k[0]), T(k[1]), T(k[2])};
    const T c = cosOf(angle), s = sinOf(angle);
    const V3<T> kp = cross3(kk, p);
    const T kdp = dot3(kk, p);
    V3<T> r;
    for (std::size_t i = 0; i < 3; ++i) r[i] = p[i] * c + kp[i] * s + kk[i] * (kdp * (1.0 - c)) + centre[i];
    return r;
}
// The axis parameter, normalised (checkParams refuses the zero vector).
Vec3d unitAxis(const ParamValue& p) {
    const Vec3d a = vec3Of(p);
    const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return l > 0.0 ? Vec3d{a[0] / l, a[1] / l, a[2] / l} : Vec3d{0.0, 0.0, 1.0};
}

// Input i of a node as a vec3 of doubles, or of duals along tangent k.

Value vecValue(const V3<double>& v) { return Value::vec3(v[0], v[1], v[2]); }
Value vecDerivative(const V3<Dual>& v) { return Value::vec3(v[0].d, v[1].d, v[2].d); }

// Interval forms, in the templates' operation order.
using IV = std::array<Interval, 3>;
IV ivec(const ValueBounds& b) { return {b[0], b[1], b[2]}; }
Interval idot(const IV& a, const IV& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Interval isquares(const IV& a) { return interval::square(a[0]) + interval::square(a[1]) + interval::square(a[2]); }
// √ of a sum of squares: sqrt is correctly rounded, hence monotone.
Interval isqrt(const Interval& x) {
    if (!x.bounded()) return Interval::entire();
    return {std::sqrt(std::max(x.lo, 0.0)), std::sqrt(std::max(x.hi, 0.0))};
}
IV icross(const IV& a, const IV& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
IV isub(const IV& a, const IV& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
ValueBounds vecBounds(const IV& v) {
    ValueBounds o;
    o.type = PinType::Vec3;
    o.c = v;
    return o;
}
ValueBounds floatBounds(const Interval& x) {
    ValueBounds o;
    o.type = PinType::Float;
    o[0] = x;
    return o;
}

NodeDef vectorNode(std::string type, std::string title, std::string description, std::vector<PinDef> inputs, PinDef out) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Vector;
    d.description = std::move(description);
    d.inputs = std::move(inputs);
    d.outputs = {std::move(out)};
    return d;
}

}  // namespace

void addVectorMathNodes(std::vector<NodeDef>& lib) {
    {
        NodeDef d = vectorNode("dot_product", "Dot product", "a · b",
                               {required("a", PinType::Vec3, "First vector"), required("b", PinType::Vec3, "Second vector")},
                               output("value", PinType::Float, "a · b"));
        const InputHandle aIn = inputHandle(d, "a"), bIn = inputHandle(d, "b");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(dot3(vin(c, aIn), vin(c, bIn))); };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(dot3(vin(c, aIn, k), vin(c, bIn, k)).d);
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds &a = in(c, aIn), &b = in(c, bIn);
            o[0] = floatBounds(idot(ivec(a), ivec(b)));
            o[0].rate = rateProduct(a.magnitude() * std::sqrt(3.0), b.rate) + rateProduct(b.magnitude() * std::sqrt(3.0), a.rate);
            o[0].frequency = a.frequency + b.frequency;
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = vectorNode("cross_product", "Cross product", "a × b",
                               {required("a", PinType::Vec3, "First vector"), required("b", PinType::Vec3, "Second vector")},
                               output("vector", PinType::Vec3, "a × b"));
        const InputHandle aIn = inputHandle(d, "a"), bIn = inputHandle(d, "b");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = vecValue(cross3(vin(c, aIn), vin(c, bIn))); };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = vecDerivative(cross3(vin(c, aIn, k), vin(c, bIn, k)));
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds &a = in(c, aIn), &b = in(c, bIn);
            o[0] = vecBounds(icross(ivec(a), ivec(b)));
            // |(a × b)'| ≤ |a'| |b| + |a| |b'|, with |v| ≤ √3 · the largest component.
            o[0].rate = rateProduct(a.magnitude() * std::sqrt(3.0), b.rate) + rateProduct(b.magnitude() * std::sqrt(3.0), a.rate);
            o[0].frequency = a.frequency + b.frequency;
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = vectorNode("length", "Length", "|v| = √(v · v); its derivative at v = 0 is taken as 0",
                               {required("v", PinType::Vec3, "Vector")}, output("value", PinType::Float, "|v|"));
        const InputHandle vIn = inputHandle(d, "v");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(length3(vin(c, vIn))); };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(length3(vin(c, vIn, k)).d);
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = floatBounds(isqrt(isquares(ivec(in(c, vIn)))));
            o[0].rate = in(c, vIn).rate;
            o[0].frequency = in(c, vIn).frequency;
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = vectorNode("distance", "Distance", "|a − b|; its derivative where a = b is taken as 0",
                               {required("a", PinType::Vec3, "First point"), required("b", PinType::Vec3, "Second point")},
                               output("value", PinType::Float, "|a − b|"));
        const InputHandle aIn = inputHandle(d, "a"), bIn = inputHandle(d, "b");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(length3(sub3(vin(c, aIn), vin(c, bIn)))); };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(length3(sub3(vin(c, aIn, k), vin(c, bIn, k))).d);
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = floatBounds(isqrt(isquares(isub(ivec(in(c, aIn)), ivec(in(c, bIn))))));
            o[0].rate = in(c, aIn).rate + in(c, bIn).rate;
            o[0].frequency = std::max(in(c, aIn).frequency, in(c, bIn).frequency);
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = vectorNode("normalize", "Normalize", "v / |v|; the zero vector gives 0, with derivative 0",
                               {required("v", PinType::Vec3, "Vector")}, output("vector", PinType::Vec3, "Unit vector (or 0)"));
        const InputHandle vIn = inputHandle(d, "v");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = vecValue(normalize3(vin(c, vIn))); };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = vecDerivative(normalize3(vin(c, vIn, k)));
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds& v = in(c, vIn);
            // |v_i| ≤ |v| up to the rounding of √(v · v): a few ulps past 1 at most.
            const double one = 1.0 + 8.0 * std::numeric_limits<double>::epsilon();
            IV r;
            for (int i = 0; i < 3; ++i) {
                const Interval& x = v[i];
                // A component that keeps its sign keeps it (0 included).
                const double lo = x.bounded() && x.lo >= 0.0 ? 0.0 : -one, hi = x.bounded() && x.hi <= 0.0 ? 0.0 : one;
                r[static_cast<std::size_t>(i)] = {lo, hi};
            }
            o[0] = vecBounds(r);
            const Interval squares = isquares(ivec(v));
            const double smallest = squares.bounded() ? std::sqrt(std::max(squares.lo, 0.0)) : 0.0;
            // |(v / |v|)'| ≤ |v'| / |v|; unbounded (a jump to 0) where v may vanish.
            o[0].rate = v.rate == 0.0 ? 0.0 : smallest > 0.0 ? v.rate / smallest : kInf;
            o[0].frequency = v.frequency;
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = vectorNode("vector_scale", "Vector scale", "v · scale (a vector times a number)",
                               {required("v", PinType::Vec3, "Vector"),
                                constantFallback("scale", PinType::Float, {1.0, 0.0, 0.0}, "Factor (unlinked: 1)")},
                               output("vector", PinType::Vec3, "v · scale"));
        const InputHandle vIn = inputHandle(d, "v"), scaleIn = inputHandle(d, "scale");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            const double s = in(c, scaleIn)[0];
            o[0] = Value::vec3(in(c, vIn)[0] * s, in(c, vIn)[1] * s, in(c, vIn)[2] * s);
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) {
                const V3<Dual> v = vin(c, vIn, k);
                const Dual s = fin(c, scaleIn, k);
                o[k] = vecDerivative(V3<Dual>{v[0] * s, v[1] * s, v[2] * s});
            }
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds &v = in(c, vIn), &s = in(c, scaleIn);
            o[0] = vecBounds({v[0] * s[0], v[1] * s[0], v[2] * s[0]});
            o[0].rate = rateProduct(s.magnitude(), v.rate) + rateProduct(v.magnitude() * std::sqrt(3.0), s.rate);
            o[0].frequency = v.frequency + s.frequency;
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = vectorNode(
            "vector_rotate", "Vector rotate",
            "Rotates the vector by angle (radians, right-handed) about the axis through center (Rodrigues' formula)",
            {fallback("vector", PinType::Vec3, InputDefault::Position, "Point to rotate (unlinked: the object-space position)"),
             constantFallback("center", PinType::Vec3, {0.0, 0.0, 0.0}, "A point on the axis (unlinked: the origin)"),
             constantFallback("angle", PinType::Float, {0.0, 0.0, 0.0}, "Angle in radians (unlinked: 0)")},
            output("vector", PinType::Vec3, "Rotated vector"));
        const InputHandle vectorIn = inputHandle(d, "vector"), centerIn = inputHandle(d, "center"), angleIn = inputHandle(d, "angle");
        d.params = {vec3Param("axis", {0.0, 0.0, 1.0}, -1e4, 1e4, "Rotation axis (normalised; not the zero vector)")};
        const ParamHandle axis = paramHandle(d.params, "axis");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            o[0] = vecValue(rotate3(vin(c, vectorIn), vin(c, centerIn), unitAxis(paramValue(c, axis)), in(c, angleIn)[0]));
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            const Vec3d k = unitAxis(paramValue(c.values, axis));
            for (std::size_t t = 0; t < c.count(); ++t)
                o[t] = vecDerivative(rotate3(vin(c, vectorIn, t), vin(c, centerIn, t), k, fin(c, angleIn, t)));
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds &v = in(c, vectorIn), &centre = in(c, centerIn), &angle = in(c, angleIn);
            const Vec3d k = unitAxis(paramValue(c, axis));
            const IV p = isub(ivec(v), ivec(centre));
            const IV kk{Interval::point(k[0]), Interval::point(k[1]), Interval::point(k[2])};
            // cos and sin: the evaluator's own values for a constant angle, else [−1, 1] (sin narrowed).
            const bool fixed = angle[0].bounded() && angle[0].lo == angle[0].hi;
            const Interval cs = fixed ? Interval::point(std::cos(angle[0].lo)) : Interval{-1.0, 1.0};
            const Interval sn = fixed ? Interval::point(std::sin(angle[0].lo)) : interval::intersect(interval::sin(angle[0]), {-1.0, 1.0});
            const IV kp = icross(kk, p);
            const Interval kdp = idot(kk, p);
            // A rotation keeps |p|: each component of the rotated p is within |p| (plus rounding).
            const Interval radius = isqrt(isquares(p));
            const double reach = radius.bounded() ? radius.hi * (1.0 + 1e-12) + 1e-300 : kInf;
            IV r;
            for (std::size_t i = 0; i < 3; ++i) {
                Interval ri = p[i] * cs + kp[i] * sn + kk[i] * (kdp * (Interval::point(1.0) - cs));
                if (std::isfinite(reach)) ri = interval::intersect(ri, {-reach, reach});
                r[i] = ri + centre[static_cast<int>(i)];
            }
            if (!angle[0].bounded()) r = {Interval::entire(), Interval::entire(), Interval::entire()};  // NaN may come in
            o[0] = vecBounds(r);
            o[0].rate = v.rate + 2.0 * centre.rate + rateProduct(reach, angle.rate);
            o[0].frequency = std::max({v.frequency, centre.frequency, angle.frequency + angle.rate / (2.0 * kPi)});
        };
        d.checkParams = [axis](Params p, std::vector<std::string>& problems) {
            const Vec3d a = vec3Of(p, axis);
            if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0) problems.push_back("vector_rotate needs an axis ≠ (0, 0, 0)");
        };
        lib.push_back(std::move(d));
    }
}

}  // namespace relevo
