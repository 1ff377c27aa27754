// Cellular node types (core/nodes/node_groups.h): Worley/Voronoi noise over a point (voronoi, 27
// cells) or uv (voronoi_2d, 9 cells), as Blender's Voronoi texture (core/voronoi.h).
#include <cmath>
#include <limits>

#include "core/node_builders.h"
#include "core/nodes/node_groups.h"
#include "core/nodes/noise_basis_support.h"
#include "core/voronoi.h"

namespace relevo {

using namespace node_builders;
using namespace noise_basis;

namespace {

NodeDef voronoiDef(bool planar) {
    NodeDef d;
    d.type = planar ? "voronoi_2d" : "voronoi";
    d.title = planar ? "Voronoi texture 2D" : "Voronoi texture";
    d.category = NodeCategory::Noise;
    d.description = planar ? "Worley/Voronoi noise over uv (9-cell search): distance to the feature points, per-cell id and colour"
                           : "Worley/Voronoi noise over p (27-cell search): distance to the feature points, per-cell id and colour";
    // 27 cells × 6 permutation lookups (162, Perlin's 14) and a distance each; 2D: 9 × 4.
    d.noiseEvaluations = planar ? 3 : 8;
    d.inputs = {planar ? fallback("uv", PinType::Vec2, InputDefault::Uv, "Point to sample (unlinked: the surface uv)")
                       : fallback("p", PinType::Vec3, InputDefault::Position,
                                  "Point to sample (unlinked: the undisplaced object-space position)")};
    d.outputs = {output("distance", PinType::Float, "The chosen feature: F1, F2, F2 − F1, the cell's id in [0, 1) or the distance to the nearest edge"),
                 colorOutput("color", "Random colour of the nearest point's cell, each channel in [0, 1]")};
    d.params = {floatParam("scale", 4.0, 0.0, 1000.0, "Scale: cells per unit of the point"),
                floatParam("jitter", 1.0, 0.0, 1.0, "Randomness: how far the feature points stray from the cell corners"),
                enumParam("feature", 0, {"f1", "f2", "f2_minus_f1", "cell_id", "distance_to_edge"},
                          "What the distance output gives (distance_to_edge is always Euclidean)"),
                enumParam("metric", 0, {"euclidean", "manhattan", "chebyshev"}, "Distance metric")};
    const InputHandle point = inputHandle(d, planar ? "uv" : "p");
    const ParamHandle scale = paramHandle(d, "scale"), jitter = paramHandle(d, "jitter"), feature = paramHandle(d, "feature"),
                      metric = paramHandle(d, "metric");
    const int dims = planar ? 2 : 3;
    // Feature and metric pick code paths: the generated programs get them as constants (only the
    // chosen distance, and the second pass only for distance_to_edge).
    d.specialisedParams = {indexOf(feature), indexOf(metric)};
    auto featureOf = [=](const auto& c) { return static_cast<VoronoiFeature>(intOf(c, feature)); };
    auto metricOf = [=](const auto& c) { return static_cast<VoronoiMetric>(intOf(c, metric)); };
    auto at = [=](const NodeEvalContext& c) {
        const Value& p = in(c, point);
        const double s = num(c, scale);
        return planar ? voronoi2(p[0] * s, p[1] * s, num(c, jitter), featureOf(c), metricOf(c))
                      : voronoi3(p[0] * s, p[1] * s, p[2] * s, num(c, jitter), featureOf(c), metricOf(c));
    };
    d.evaluate = [=](const NodeEvalContext& c, std::span<Value> out) {
        const VoronoiSample v = at(c);
        out[0] = Value::scalar(v.distance);
        out[1] = Value::vec3(v.color[0], v.color[1], v.color[2]);
    };
    // distance' = scale · ∇distance · p' (the metric's gradient at the chosen point, core/voronoi.h);
    // the colour is constant per cell (derivative 0, the evaluator's preset).
    d.tangent = [=](const NodeTangentContext& c, std::span<Value> out) {
        const VoronoiSample v = at(c.values);
        const double s = num(c.values, scale);
        for (std::size_t k = 0; k < c.count(); ++k) {
            const Value& dp = inputTangent(c, point, k);
            double sum = 0.0;
            for (int i = 0; i < dims; ++i) sum += v.gradient[static_cast<std::size_t>(i)] * dp[i];
            out[k] = Value::scalar(s * sum);
        }
    };
    d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> out) {
        const ValueBounds& p = in(c, point);
        if (!pointBounded(p)) {
            out[0] = unknownBounds();
            out[1] = unknownBounds(PinType::Vec3);
            return;
        }
        const VoronoiFeature f = featureOf(c);
        const double hi = voronoiUpperBound(dims, f, metricOf(c));
        const double s = num(c, scale);
        ValueBounds distance;
        // distance_to_edge is ≥ 0 in exact arithmetic; its rounding may dip a hair below.
        distance[0] = Interval{f == VoronoiFeature::DistanceToEdge ? -1e-9 : 0.0, hi * (1 + 1e-9)};
        distance.rate = s == 0.0 ? 0.0 : rateProduct(s * voronoiLipschitz(dims, f, metricOf(c)), p.rate);
        distance.frequency = rateProduct(s, p.rate);
        out[0] = distance;
        ValueBounds color;
        color.type = PinType::Vec3;
        for (int i = 0; i < 3; ++i) color[i] = Interval{0.0, 1.0};
        color.rate = s == 0.0 ? 0.0 : rateProduct(std::numeric_limits<double>::infinity(), p.rate);  // steps at cell edges
        color.frequency = rateProduct(s, p.rate);
        out[1] = color;
    };
    return d;
}

}  // namespace

void addCellularNodes(std::vector<NodeDef>& lib) {
    lib.push_back(voronoiDef(false));
    lib.push_back(voronoiDef(true));
}

}  // namespace relevo
