// Colour ramp and float curve (core/nodes/node_groups.h): remappings the user draws, as Blender's Color
// Ramp and Float Curve, with up to kSlots stops or points stored as numbered parameters (position_1,
// color_1, ...; point_1, ...) and a count; the inspector edits them with a gradient or curve widget.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/diagnostic.h"
#include "core/node_builders.h"
#include "core/nodes/node_groups.h"
#include "core/ramp_curve.h"

namespace relevo {
namespace {

using namespace node_builders;

constexpr int kSlots = 8;  // stops of a ramp, points of a curve (RELEVO_RAMP_SLOTS)

std::string slotName(const char* base, int i) { return std::string(base) + "_" + std::to_string(i + 1); }

// Handles of the numbered parameters (core/node_builders.h), found by name once from the definition.
struct RampHandles {
    InputHandle fac;
    ParamHandle interpolation, stops;
    std::array<ParamHandle, kSlots> position, color;
    explicit RampHandles(const NodeDef& d)
        : fac(inputHandle(d, "fac")), interpolation(paramHandle(d, "interpolation")), stops(paramHandle(d, "stops")) {
        for (int i = 0; i < kSlots; ++i) {
            position[static_cast<std::size_t>(i)] = paramHandle(d, slotName("position", i));
            color[static_cast<std::size_t>(i)] = paramHandle(d, slotName("color", i));
        }
    }
    std::vector<RampStop> read(Params p) const {
        std::vector<RampStop> s(static_cast<std::size_t>(std::clamp(intOf(p, stops), 2, kSlots)));
        for (std::size_t i = 0; i < s.size(); ++i) s[i] = {num(p, position[i]), paramValue(p, color[i]).number};
        return s;
    }
    RampInterpolation mode(Params p) const { return static_cast<RampInterpolation>(intOf(p, interpolation)); }
};

struct CurveHandles {
    InputHandle value;
    ParamHandle points;
    std::array<ParamHandle, kSlots> point;
    explicit CurveHandles(const NodeDef& d) : value(inputHandle(d, "value")), points(paramHandle(d, "points")) {
        for (int i = 0; i < kSlots; ++i) point[static_cast<std::size_t>(i)] = paramHandle(d, slotName("point", i));
    }
    std::vector<CurvePoint> read(Params p) const {
        std::vector<CurvePoint> s(static_cast<std::size_t>(std::clamp(intOf(p, points), 2, kSlots)));
        for (std::size_t i = 0; i < s.size(); ++i) {
            const auto& v = paramValue(p, point[i]).number;
            s[i] = {v[0], v[1]};
        }
        return s;
    }
};

double norm(const Rgb& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// [lo, hi] widened by a few ulps: a blend or a cubic of values in [lo, hi] may round just past them.
Interval withRounding(double lo, double hi) {
    const double e = 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)});
    return {lo - e, hi + e};
}

NodeDef colorRamp() {
    NodeDef d;
    d.type = "color_ramp";
    d.title = "Color ramp";
    d.category = NodeCategory::Color;
    d.description = "Maps a factor to a colour through up to 8 stops (Blender's Color Ramp): constant, linear or ease between them";
    d.inputs = {constantFallback("fac", PinType::Float, {0.5, 0, 0}, "Position along the ramp")};
    d.outputs = {colorOutput("color", "The ramp's colour at fac")};
    d.params = {enumParam("interpolation", 0, {"linear", "constant", "ease"}, "How colours blend between stops"),
                intParam("stops", 2, 2, kSlots, "Stops in use (the first this many)")};
    for (int i = 0; i < kSlots; ++i) {
        const double at = double(i) / double(kSlots - 1), grey = i == 0 ? 0.0 : 1.0;
        d.params.push_back(floatParam(slotName("position", i), i < 2 ? double(i) : at, 0.0, 1.0, "Position of stop " + std::to_string(i + 1)));
        d.params.push_back(colorParam(slotName("color", i), {grey, grey, grey}, "Colour of stop " + std::to_string(i + 1)));
        d.params[d.params.size() - 2].listSlot = d.params.back().listSlot = i;
    }
    d.editor = NodeEditorWidget::ColorRamp;
    const RampHandles h(d);
    d.listCount = indexOf(h.stops);
    d.evaluate = [h](const NodeEvalContext& c, std::span<Value> o) {
        const Rgb v = rampColor(h.read(c.params), h.mode(c.params), in(c, h.fac)[0]);
        o[0] = Value::vec3(v[0], v[1], v[2]);
    };
    d.tangent = [h](const NodeTangentContext& c, std::span<Value> o) {
        Rgb slope;
        rampColor(h.read(c.values.params), h.mode(c.values.params), in(c.values, h.fac)[0], &slope);
        for (std::size_t k = 0; k < c.count(); ++k) {
            const double dt = inputTangent(c, h.fac, k)[0];
            o[k] = Value::vec3(slope[0] * dt, slope[1] * dt, slope[2] * dt);
        }
    };
    // Every colour is a convex combination of two stops': within the stops' per-channel range. The
    // slope is at most 1.5 |Δc| / Δp (ease's peak), over the segments the factor can reach.
    d.bounds = [h](const NodeBoundsContext& c, std::span<ValueBounds> o) {
        const std::vector<RampStop> stops = h.read(c.params);
        ValueBounds b;
        b.type = PinType::Vec3;
        for (std::size_t k = 0; k < 3; ++k) {
            double lo = stops[0].color[k], hi = lo;
            for (const RampStop& s : stops) lo = std::min(lo, s.color[k]), hi = std::max(hi, s.color[k]);
            b.c[k] = withRounding(lo, hi);
        }
        double slope = 0.0;
        if (h.mode(c.params) != RampInterpolation::Constant)
            for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
                const double span = stops[i + 1].position - stops[i].position;
                if (span <= 0.0) continue;
                Rgb delta;
                for (std::size_t k = 0; k < 3; ++k) delta[k] = stops[i + 1].color[k] - stops[i].color[k];
                slope = std::max(slope, 1.5 * norm(delta) / span);
            }
        const ValueBounds& fac = in(c, h.fac);
        if (!fac.bounded())  // a NaN factor (0/0 upstream) gives NaN: nothing is known
            for (Interval& i : b.c) i = Interval::entire();
        // Constant interpolation jumps: no Lipschitz bound unless every stop has one colour.
        const bool jumps = h.mode(c.params) == RampInterpolation::Constant && b.c[0].width() + b.c[1].width() + b.c[2].width() > 0.0;
        b.rate = jumps ? std::numeric_limits<double>::infinity() : rateProduct(slope, fac.rate);
        b.frequency = fac.frequency;
        o[0] = b;
    };
    d.checkParams = [h](Params p, std::vector<std::string>& problems) {
        const std::vector<RampStop> stops = h.read(p);
        for (std::size_t i = 0; i + 1 < stops.size(); ++i)
            if (stops[i + 1].position < stops[i].position)
                problems.push_back("color_ramp's stops must be in order: position_" + std::to_string(i + 2) + " (" +
                                   formatNumber(stops[i + 1].position) + ") is before position_" + std::to_string(i + 1) + " (" +
                                   formatNumber(stops[i].position) + ")");
    };
    return d;
}

NodeDef floatCurve() {
    NodeDef d;
    d.type = "float_curve";
    d.title = "Float curve";
    d.category = NodeCategory::Math;
    d.description = "Remaps a value through a smooth monotone curve drawn by up to 8 points (Blender's Float Curve), flat beyond the ends";
    d.inputs = {constantFallback("value", PinType::Float, {0.5, 0, 0}, "Value to remap")};
    d.outputs = {output("value", PinType::Float, "The curve at the input")};
    d.params = {intParam("points", 3, 2, kSlots, "Points in use (the first this many)")};
    const std::array<std::array<double, 2>, kSlots> defaults{{{0, 0}, {0.5, 0.25}, {1, 1}, {1.2, 1}, {1.4, 1}, {1.6, 1}, {1.8, 1}, {2, 1}}};
    for (int i = 0; i < kSlots; ++i) {
        const auto& v = defaults[static_cast<std::size_t>(i)];
        d.params.push_back(vec2Param(slotName("point", i), v[0], v[1], -100.0, 100.0, "Point " + std::to_string(i + 1) + " (x, y)"));
        d.params.back().listSlot = i;
    }
    d.editor = NodeEditorWidget::FloatCurve;
    const CurveHandles h(d);
    d.listCount = indexOf(h.points);
    d.evaluate = [h](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(curveValue(h.read(c.params), in(c, h.value)[0])); };
    d.tangent = [h](const NodeTangentContext& c, std::span<Value> o) {
        double slope = 0.0;
        curveValue(h.read(c.values.params), in(c.values, h.value)[0], &slope);
        for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(slope * inputTangent(c, h.value, k)[0]);
    };
    // Monotone segments stay between their points' y (core/ramp_curve.h).
    d.bounds = [h](const NodeBoundsContext& c, std::span<ValueBounds> o) {
        const std::vector<CurvePoint> p = h.read(c.params);
        double lo = p[0].y, hi = p[0].y;
        for (const CurvePoint& q : p) lo = std::min(lo, q.y), hi = std::max(hi, q.y);
        const double slope = curveSlopeBound(p);
        ValueBounds b;
        b.type = PinType::Float;
        const ValueBounds& x = in(c, h.value);
        b.c[0] = x.bounded() ? withRounding(lo, hi) : Interval::entire();  // NaN in, NaN out
        b.rate = rateProduct(slope, x.rate);
        b.frequency = x.frequency;
        o[0] = b;
    };
    d.checkParams = [h](Params p, std::vector<std::string>& problems) {
        const std::vector<CurvePoint> points = h.read(p);
        for (std::size_t i = 0; i + 1 < points.size(); ++i)
            if (!(points[i + 1].x > points[i].x))
                problems.push_back("float_curve's points must have increasing x: point_" + std::to_string(i + 2) + " (x " +
                                   formatNumber(points[i + 1].x) + ") is not right of point_" + std::to_string(i + 1) + " (x " +
                                   formatNumber(points[i].x) + ")");
    };
    return d;
}

}  // namespace

void addRampNodes(std::vector<NodeDef>& lib) {
    lib.push_back(colorRamp());
    lib.push_back(floatCurve());
}

}  // namespace relevo
