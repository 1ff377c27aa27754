// Colour ramps and float curves (core/ramp_curve.h).
#include "core/ramp_curve.h"

#include <algorithm>
#include <cmath>

namespace relevo {

Rgb rampColor(std::span<const RampStop> stops, RampInterpolation interpolation, double t, Rgb* slope) {
    if (slope) *slope = {0, 0, 0};
    if (stops.empty()) return {0, 0, 0};
    if (t < stops.front().position) return stops.front().color;
    for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
        const RampStop& a = stops[i];
        const RampStop& b = stops[i + 1];
        if (t >= b.position) continue;  // also skips an empty segment (p_i = p_{i+1})
        if (interpolation == RampInterpolation::Constant) return a.color;
        const double h = b.position - a.position, f = (t - a.position) / h;
        const bool ease = interpolation == RampInterpolation::Ease;
        const double w = ease ? f * f * (3.0 - 2.0 * f) : f;
        const double dw = (ease ? 6.0 * f * (1.0 - f) : 1.0) / h;
        Rgb c{};
        for (std::size_t k = 0; k < 3; ++k) {
            c[k] = a.color[k] + (b.color[k] - a.color[k]) * w;
            if (slope) (*slope)[k] = (b.color[k] - a.color[k]) * dw;
        }
        return c;
    }
    return stops.back().color;
}

namespace {

// Fritsch–Butland: 2 d0 d1 / (d0 + d1) where the secants agree in sign, else 0.
double interiorTangent(double d0, double d1) { return d0 * d1 > 0.0 ? 2.0 * d0 * d1 / (d0 + d1) : 0.0; }

double secant(std::span<const CurvePoint> p, std::size_t k) { return (p[k + 1].y - p[k].y) / (p[k + 1].x - p[k].x); }

double tangent(std::span<const CurvePoint> p, std::size_t k) {
    const std::size_t n = p.size();
    if (k == 0) return secant(p, 0);
    if (k == n - 1) return secant(p, n - 2);
    return interiorTangent(secant(p, k - 1), secant(p, k));
}

}  // namespace

double curveSlopeBound(std::span<const CurvePoint> p) {
    double bound = 0.0;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
        const double dx = p[k + 1].x - p[k].x;
        if (dx > 0.0)
            bound = std::max(bound, 1.5 * std::abs(p[k + 1].y - p[k].y) / dx + std::abs(tangent(p, k)) + std::abs(tangent(p, k + 1)));
    }
    return bound;
}

double curveValue(std::span<const CurvePoint> p, double x, double* slope) {
    if (slope) *slope = 0.0;
    if (p.empty()) return 0.0;
    if (p.size() == 1 || x <= p.front().x) return p.front().y;
    if (x >= p.back().x) return p.back().y;
    std::size_t k = 0;
    while (k + 2 < p.size() && x >= p[k + 1].x) ++k;
    const double h = p[k + 1].x - p[k].x, t = (x - p[k].x) / h;
    const double m0 = tangent(p, k) * h, m1 = tangent(p, k + 1) * h;
    const double t2 = t * t, t3 = t2 * t;
    const double y = (2 * t3 - 3 * t2 + 1) * p[k].y + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p[k + 1].y + (t3 - t2) * m1;
    if (slope)
        *slope = ((6 * t2 - 6 * t) * p[k].y + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p[k + 1].y + (3 * t2 - 2 * t) * m1) / h;
    return y;
}

}  // namespace relevo
