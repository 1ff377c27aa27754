#include "core/voronoi.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lattice_hash.h"

namespace relevo {
namespace {

using V3 = std::array<double, 3>;

double metricDistance(const V3& d, int dims, VoronoiMetric metric) {
    switch (metric) {
        case VoronoiMetric::Manhattan: return std::abs(d[0]) + std::abs(d[1]) + (dims == 3 ? std::abs(d[2]) : 0.0);
        case VoronoiMetric::Chebyshev: return std::max({std::abs(d[0]), std::abs(d[1]), dims == 3 ? std::abs(d[2]) : 0.0});
        case VoronoiMetric::Euclidean: break;
    }
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}
double signOf(double x) { return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0; }

// ∂ distance(q − s) / ∂s for the sample point s, d = q − s: Euclidean −d/|d| (0 at d = 0), Manhattan
// −sign(d), Chebyshev −sign(d_k) along the first axis k of the largest |d_k|.
V3 metricGradient(const V3& d, int dims, VoronoiMetric metric) {
    V3 g{0, 0, 0};
    switch (metric) {
        case VoronoiMetric::Manhattan:
            for (int i = 0; i < dims; ++i) g[static_cast<std::size_t>(i)] = -signOf(d[static_cast<std::size_t>(i)]);
            return g;
        case VoronoiMetric::Chebyshev: {
            std::size_t k = 0;
            for (std::size_t i = 1; i < static_cast<std::size_t>(dims); ++i)
                if (std::abs(d[i]) > std::abs(d[k])) k = i;
            g[k] = -signOf(d[k]);
            return g;
        }
        case VoronoiMetric::Euclidean: break;
    }
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (length > 0.0)
        for (std::size_t i = 0; i < 3; ++i) g[i] = -d[i] / length;
    return g;
}

// The feature point's offset in its cell, component i of 3: 10 bits of mix32(h) each, in [0, 1].
double featureComponent(int hash, int i) {
    return static_cast<double>((lattice::mix32(static_cast<std::uint32_t>(hash)) >> (10 * i)) & 1023u) / 1023.0;
}
// The cell's colour, channel i: a byte of mix32(h + 256) each, in [0, 1].
double colorChannel(int hash, int i) {
    return static_cast<double>((lattice::mix32(static_cast<std::uint32_t>(hash) + 256u) >> (8 * i)) & 255u) / 255.0;
}

struct Candidate {
    V3 d{0, 0, 0};  // feature point − sample, in the sample cell's local coordinates
    int hash = 0;
};

// The search: dims 2 or 3, f the sample's offset in its cell, cell its wrapped index.
VoronoiSample search(int dims, const V3& f, const std::array<int, 3>& cell, double jitter, VoronoiFeature feature,
                     VoronoiMetric metric) {
    const int cells = dims == 3 ? 27 : 9;
    auto candidate = [&](int i) {
        const int ox = i % 3 - 1, oy = (i / 3) % 3 - 1, oz = dims == 3 ? i / 9 - 1 : 0;
        Candidate c;
        c.hash = dims == 3 ? lattice::hash3(cell[0] + ox, cell[1] + oy, cell[2] + oz) : lattice::hash2(cell[0] + ox, cell[1] + oy);
        const double r[3] = {featureComponent(c.hash, 0), featureComponent(c.hash, 1), dims == 3 ? featureComponent(c.hash, 2) : 0.0};
        c.d = {ox + jitter * r[0] - f[0], oy + jitter * r[1] - f[1], dims == 3 ? oz + jitter * r[2] - f[2] : 0.0};
        return c;
    };
    const VoronoiMetric firstMetric = feature == VoronoiFeature::DistanceToEdge ? VoronoiMetric::Euclidean : metric;
    constexpr double kFar = std::numeric_limits<double>::max();
    double d1 = kFar, d2 = kFar;
    Candidate c1, c2;
    for (int i = 0; i < cells; ++i) {
        const Candidate c = candidate(i);
        const double d = metricDistance(c.d, dims, firstMetric);
        if (d < d1) {
            d2 = d1;
            c2 = c1;
            d1 = d;
            c1 = c;
        } else if (d < d2) {
            d2 = d;
            c2 = c;
        }
    }
    VoronoiSample s;
    s.color = {colorChannel(c1.hash, 0), colorChannel(c1.hash, 1), colorChannel(c1.hash, 2)};
    switch (feature) {
        case VoronoiFeature::F1:
            s.distance = d1;
            s.gradient = metricGradient(c1.d, dims, metric);
            break;
        case VoronoiFeature::F2:
            s.distance = d2;
            s.gradient = metricGradient(c2.d, dims, metric);
            break;
        case VoronoiFeature::F2MinusF1: {
            s.distance = d2 - d1;
            const V3 g1 = metricGradient(c1.d, dims, metric), g2 = metricGradient(c2.d, dims, metric);
            s.gradient = {g2[0] - g1[0], g2[1] - g1[1], g2[2] - g1[2]};
            break;
        }
        case VoronoiFeature::CellId: s.distance = c1.hash / 256.0; break;
        case VoronoiFeature::DistanceToEdge: {
            // Second pass: the distance from the sample to the bisector of the nearest point m and each
            // other point r: dot((m + r)/2 − s, n) with n = (r − m)/|r − m|, whose gradient in s is −n.
            double edge = kFar;
            V3 normal{0, 0, 0};
            for (int i = 0; i < cells; ++i) {
                const Candidate c = candidate(i);
                const V3 e{c.d[0] - c1.d[0], c.d[1] - c1.d[1], c.d[2] - c1.d[2]};
                const double e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
                if (e2 <= 1e-10) continue;  // the nearest point itself (or one on top of it)
                const double length = std::sqrt(e2);
                const V3 n{e[0] / length, e[1] / length, e[2] / length};
                const double d = 0.5 * ((c1.d[0] + c.d[0]) * n[0] + (c1.d[1] + c.d[1]) * n[1] + (c1.d[2] + c.d[2]) * n[2]);
                if (d < edge) {
                    edge = d;
                    normal = n;
                }
            }
            s.distance = edge == kFar ? 0.0 : edge;
            s.gradient = {-normal[0], -normal[1], -normal[2]};
            break;
        }
    }
    return s;
}

}  // namespace

VoronoiSample voronoi3(double x, double y, double z, double jitter, VoronoiFeature feature, VoronoiMetric metric) {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    return search(3, {x - fx, y - fy, z - fz}, {lattice::wrap(fx), lattice::wrap(fy), lattice::wrap(fz)}, jitter, feature, metric);
}

VoronoiSample voronoi2(double x, double y, double jitter, VoronoiFeature feature, VoronoiMetric metric) {
    const double fx = std::floor(x), fy = std::floor(y);
    return search(2, {x - fx, y - fy, 0.0}, {lattice::wrap(fx), lattice::wrap(fy), 0}, jitter, feature, metric);
}

double voronoiUpperBound(int dimension, VoronoiFeature feature, VoronoiMetric metric) {
    const bool three = dimension == 3;
    // F1: the own cell's point is within the cell; F2: the farther of it and the +x neighbour's.
    double f1 = 0.0, f2 = 0.0;
    switch (metric) {
        case VoronoiMetric::Euclidean: f1 = three ? std::sqrt(3.0) : std::sqrt(2.0); f2 = three ? std::sqrt(6.0) : std::sqrt(5.0); break;
        case VoronoiMetric::Manhattan: f1 = three ? 3.0 : 2.0; f2 = three ? 4.0 : 3.0; break;
        case VoronoiMetric::Chebyshev: f1 = 1.0; f2 = 2.0; break;
    }
    switch (feature) {
        case VoronoiFeature::F1: return f1;
        case VoronoiFeature::F2:
        case VoronoiFeature::F2MinusF1: return f2;
        case VoronoiFeature::CellId: return 1.0;
        case VoronoiFeature::DistanceToEdge: return three ? std::sqrt(6.0) : std::sqrt(5.0);
    }
    return f2;
}

double voronoiLipschitz(int dimension, VoronoiFeature feature, VoronoiMetric metric) {
    if (feature == VoronoiFeature::CellId) return std::numeric_limits<double>::infinity();
    // The norm of the metric's gradient: 1 (Euclidean, Chebyshev), √dimension (Manhattan).
    const double one = metric == VoronoiMetric::Manhattan && feature != VoronoiFeature::DistanceToEdge ? std::sqrt(double(dimension)) : 1.0;
    return feature == VoronoiFeature::F2MinusF1 ? 2.0 * one : one;
}

}  // namespace relevo
