// Rays against the true displaced surface; see ray_cast.h for the method and its limits.
#include "core/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace relevo {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

using Vec3 = std::array<double, 3>;

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 along(const Ray& ray, double t) { return add(ray.origin, scale(ray.direction, t)); }

// x mod 1 in [0, 1).
double wrap01(double x) {
    double w = x - std::floor(x);
    if (!(w < 1.0)) w = 0.0;
    return w;
}

// atan2(y, x) / 2π in [0, 1).
double turn(double y, double x) {
    double w = std::atan2(y, x) / kTwoPi;
    if (w < 0.0) w += 1.0;
    if (!(w < 1.0)) w = 0.0;
    return w;
}

// Which of (u, v) is periodic on each surface.
std::array<bool, 2> periodic(SurfaceKind kind) {
    switch (kind) {
        case SurfaceKind::Sphere: return {false, true};
        case SurfaceKind::Cylinder: return {true, false};
        case SurfaceKind::Torus: return {true, true};
        case SurfaceKind::Plane: return {false, false};
    }
    return {false, false};
}

// [t0, t1] ∩ {t : lo ≤ o + t·d ≤ hi} along one axis.
bool clipSlab(double o, double d, double lo, double hi, double& t0, double& t1) {
    if (d == 0.0) return o >= lo && o <= hi;
    double a = (lo - o) / d, b = (hi - o) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 <= t1;
}

// [t0, t1] ∩ {t : |o + t·d| ≤ radius} in the first `dims` components (3: a sphere, 2: an infinite
// cylinder about z).
bool clipRound(const Vec3& o, const Vec3& d, int dims, double radius, double& t0, double& t1) {
    double a = 0.0, b = 0.0, c = -radius * radius;
    for (int i = 0; i < dims; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        a += d[k] * d[k];
        b += o[k] * d[k];
        c += o[k] * o[k];
    }
    if (a == 0.0) return c <= 0.0;
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;
    // The stable pair of roots of a t² + 2 b t + c.
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    double r0 = q / a, r1 = q != 0.0 ? c / q : 0.0;
    if (r0 > r1) std::swap(r0, r1);
    t0 = std::max(t0, r0);
    t1 = std::min(t1, r1);
    return t0 <= t1;
}

}  // namespace

std::optional<SurfaceCoordinates> surfaceCoordinates(SurfaceKind kind, const std::array<double, 3>& x,
                                                     const SurfaceShape& shape) {
    switch (kind) {
        case SurfaceKind::Sphere: {
            const double rho = std::hypot(x[0], x[1]);
            return SurfaceCoordinates{std::atan2(rho, x[2]) / kPi, turn(x[1], x[0]),
                                      std::hypot(x[0], x[1], x[2]) - shape.radius};
        }
        case SurfaceKind::Cylinder: {
            const double h = shape.cylinderHeight;
            const double v = (x[2] + 0.5 * h) / h;
            if (!(v >= 0.0 && v <= 1.0)) return std::nullopt;
            return SurfaceCoordinates{turn(x[1], x[0]), v, std::hypot(x[0], x[1]) - shape.radius};
        }
        case SurfaceKind::Torus: {
            const double a = std::hypot(x[0], x[1]) - shape.torusMajor;
            return SurfaceCoordinates{turn(x[1], x[0]), turn(x[2], a), std::hypot(a, x[2]) - shape.torusMinor};
        }
        case SurfaceKind::Plane: {
            const double size = shape.planeSize;
            const double u = x[0] / size + 0.5, v = x[1] / size + 0.5;
            if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0)) return std::nullopt;
            return SurfaceCoordinates{u, v, x[2]};
        }
    }
    return std::nullopt;
}

DisplacedSurface::DisplacedSurface(const Evaluator& evaluator, SurfaceKind kind, const SurfaceShape& shape,
                                   double heightScale, std::array<double, 2> heightBounds, double maxFrequency,
                                   double heightRate)
    : evaluator_(&evaluator),
      kind_(kind),
      shape_(shape),
      heightScale_(heightScale),
      lo_(heightBounds[0]),
      hi_(heightBounds[1]),
      maxFrequency_(maxFrequency) {
    bool shapeOk = false;
    switch (kind) {
        case SurfaceKind::Sphere: shapeOk = shape.radius > 0.0; break;
        case SurfaceKind::Cylinder: shapeOk = shape.radius > 0.0 && shape.cylinderHeight > 0.0; break;
        case SurfaceKind::Torus: shapeOk = shape.torusMajor > 0.0 && shape.torusMinor > 0.0; break;
        case SurfaceKind::Plane: shapeOk = shape.planeSize > 0.0; break;
    }
    usable_ = shapeOk && std::isfinite(heightScale) && std::isfinite(lo_) && std::isfinite(hi_) && lo_ <= hi_;
    if (!usable_) return;
    // H·h for h in [lo, hi], rounded as pointAt rounds it (monotone in h).
    dMin_ = std::min(heightScale * lo_, heightScale * hi_);
    dMax_ = std::max(heightScale * lo_, heightScale * hi_);

    // |∇f| ≤ 1 + |H| · rate · J inside the shell, J the largest stretch of the projection onto the base
    // surface there (∇d and the tangential ∇(h ∘ projection) are orthogonal, and |∇d| = 1).
    if (heightRate >= 0.0 && std::isfinite(heightRate) && coordinatesUnique()) {
        double stretch = 1.0;
        const double r = kind == SurfaceKind::Torus ? shape.torusMinor : shape.radius;
        switch (kind) {
            case SurfaceKind::Sphere: stretch = r / (r + dMin_); break;
            case SurfaceKind::Cylinder: stretch = std::max(1.0, r / (r + dMin_)); break;
            case SurfaceKind::Torus: {
                const double R = shape.torusMajor;
                stretch = std::max({1.0, r / (r + dMin_), (R + r) / (R + r + dMin_), (R - r) / (R - r - dMax_)});
                break;
            }
            case SurfaceKind::Plane: stretch = 1.0; break;
        }
        const double l = 1.0 + std::abs(heightScale) * heightRate * stretch;
        if (std::isfinite(l)) lipschitz_ = l * (1.0 + 1e-9);
    }
}

bool DisplacedSurface::coordinatesUnique() const {
    if (!usable_) return false;
    switch (kind_) {
        case SurfaceKind::Sphere:
        case SurfaceKind::Cylinder: return shape_.radius + dMin_ > 0.0;
        case SurfaceKind::Torus: return shape_.torusMinor + dMin_ > 0.0 && shape_.torusMinor + dMax_ < shape_.torusMajor;
        case SurfaceKind::Plane: return true;
    }
    return false;
}

double DisplacedSurface::defaultStep() const {
    const double extent = surfaceMaxExtent(kind_, shape_) + std::max(std::abs(dMin_), std::abs(dMax_));
    double step = extent / 128.0;
    const double thickness = dMax_ - dMin_;
    if (thickness > 0.0) step = std::min(step, thickness / 64.0);
    if (maxFrequency_ > 0.0 && std::isfinite(maxFrequency_)) step = std::min(step, 0.25 / maxFrequency_);
    return step;
}

double DisplacedSurface::defaultNormalStep() const {
    const double extent = surfaceMaxExtent(kind_, shape_) + std::max(std::abs(dMin_), std::abs(dMax_));
    double step = 1e-5 * extent;
    if (maxFrequency_ > 0.0 && std::isfinite(maxFrequency_)) step = std::min(step, 1e-3 / (kTwoPi * maxFrequency_));
    return step;
}

double DisplacedSurface::heightAt(double u, double v) const {
    const SurfaceFrame frame = evaluateSurface(kind_, u, v, shape_);
    SurfacePoint point;
    point.position = frame.position;
    point.uv = {u, v};
    point.normal = frame.normal;
    return evaluator_->evaluate(point).displacement;
}

std::array<double, 3> DisplacedSurface::pointAt(double u, double v) const {
    const SurfaceFrame frame = evaluateSurface(kind_, u, v, shape_);
    SurfacePoint point;
    point.position = frame.position;
    point.uv = {u, v};
    point.normal = frame.normal;
    const double h = evaluator_->evaluate(point).displacement;
    return add(frame.position, scale(frame.normal, heightScale_ * h));
}

double DisplacedSurface::height(double u, double v) const {
    const auto p = periodic(kind_);
    return heightAt(p[0] ? wrap01(u) : u, p[1] ? wrap01(v) : v);
}

std::array<double, 3> DisplacedSurface::point(double u, double v) const {
    const auto p = periodic(kind_);
    return pointAt(p[0] ? wrap01(u) : u, p[1] ? wrap01(v) : v);
}

std::optional<double> DisplacedSurface::implicitValue(const std::array<double, 3>& x) const {
    const auto c = surfaceCoordinates(kind_, x, shape_);
    if (!c) return std::nullopt;
    return c->d - heightScale_ * heightAt(c->u, c->v);
}

DisplacedSurface::Sample DisplacedSurface::sample(const std::array<double, 3>& x) const {
    Sample s;
    const auto c = surfaceCoordinates(kind_, x, shape_);
    if (!c) return s;
    s.valid = true;
    if (c->d > dMax_) {
        s.value = c->d - dMax_;  // f ≥ d − dMax > 0
    } else if (c->d < dMin_) {
        s.value = c->d - dMin_;  // f ≤ d − dMin < 0
    } else {
        s.inShell = true;
        s.value = c->d - heightScale_ * heightAt(c->u, c->v);
    }
    return s;
}

// 4th-order central difference of a vector function of one parameter.
template <typename F>
static std::array<double, 3> derivative(F&& f, double x, double e) {
    const Vec3 a = f(x - 2.0 * e), b = f(x - e), c = f(x + e), d = f(x + 2.0 * e);
    Vec3 r{};
    for (std::size_t i = 0; i < 3; ++i) r[i] = ((a[i] - d[i]) + 8.0 * (c[i] - b[i])) / (12.0 * e);
    return r;
}

std::array<double, 3> DisplacedSurface::normal(double u, double v) const {
    const auto p = periodic(kind_);
    const double uw = p[0] ? wrap01(u) : u, vw = p[1] ? wrap01(v) : v;
    const SurfaceUnitFrame f = evaluateUnitFrame(kind_, uw, vw, shape_);
    SurfacePoint point;
    point.position = f.position;
    point.uv = {uw, vw};
    point.normal = f.normal;
    const std::array<SurfaceTangent, 2> tangents{SurfaceTangent{f.tangent, f.uvDt, f.normalDt},
                                                 SurfaceTangent{f.bitangent, f.uvDb, f.normalDb}};
    const MaterialJet jet = evaluator_->evaluateJet(point, tangents);
    // P = S + H·h·N moved one object unit along T: P_T = T + H (h_T N + h N_T); along B likewise.
    const double hs = heightScale_ * jet.displacement;
    const Vec3 pt = add(add(f.tangent, scale(f.normal, heightScale_ * jet.derivatives[0])), scale(f.normalDt, hs));
    const Vec3 pb = add(add(f.bitangent, scale(f.normal, heightScale_ * jet.derivatives[1])), scale(f.normalDb, hs));
    const Vec3 n = cross(pt, pb);
    const double len = length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return f.normal;
    return scale(n, 1.0 / len);
}

std::array<double, 3> DisplacedSurface::differenceNormal(double u, double v, double step) const {
    const double s = step > 0.0 ? step : defaultNormalStep();
    const auto p = periodic(kind_);
    const double uw = p[0] ? wrap01(u) : u, vw = p[1] ? wrap01(v) : v;
    if (kind_ == SurfaceKind::Sphere && std::sin(kPi * uw) < 0.1) return polarCapNormal(uw, vw, s);
    const Vec3 base = evaluateSurface(kind_, uw, vw, shape_).normal;
    const auto metric = surfaceMetric(kind_, uw, vw, shape_);
    if (!(metric[0] > 0.0 && metric[1] > 0.0)) return base;
    const double eu = s / metric[0], ev = s / metric[1];
    const Vec3 pu = derivative([&](double x) { return pointAt(p[0] ? wrap01(x) : x, vw); }, uw, eu);
    const Vec3 pv = derivative([&](double x) { return pointAt(uw, p[1] ? wrap01(x) : x); }, vw, ev);
    const Vec3 n = cross(pu, pv);
    const double len = length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return base;
    return scale(n, 1.0 / len);
}

// Near the poles (u, v) degenerate; a chart of directions q = (N0 + a e1 + b e2) / |…| around the
// point's direction N0, with e1 × e2 = N0, is regular there. P(q) = P(u(q), v(q)).
std::array<double, 3> DisplacedSurface::polarCapNormal(double u, double v, double step) const {
    const Vec3 n0 = evaluateSurface(kind_, u, v, shape_).normal;
    const Vec3 axis = std::abs(n0[2]) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
    Vec3 e1 = cross(axis, n0);
    e1 = scale(e1, 1.0 / length(e1));
    const Vec3 e2 = cross(n0, e1);
    const double r = shape_.radius;
    auto displaced = [&](double a, double b) {
        const Vec3 q = add(n0, add(scale(e1, a), scale(e2, b)));
        const auto c = surfaceCoordinates(SurfaceKind::Sphere, scale(q, r / length(q)), shape_);
        return pointAt(c->u, c->v);
    };
    const double e = step / r;
    const Vec3 pa = derivative([&](double x) { return displaced(x, 0.0); }, 0.0, e);
    const Vec3 pb = derivative([&](double x) { return displaced(0.0, x); }, 0.0, e);
    const Vec3 n = cross(pa, pb);
    const double len = length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return n0;
    return scale(n, 1.0 / len);
}

bool DisplacedSurface::clip(const Ray& ray, double& t0, double& t1) const {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    const double reach = std::max(std::abs(dMin_), std::abs(dMax_));
    const double pad = 1e-9 * (surfaceMaxExtent(kind_, shape_) + reach) + 1e-300;
    switch (kind_) {
        case SurfaceKind::Sphere: return clipRound(o, d, 3, shape_.radius + dMax_ + pad, t0, t1);
        case SurfaceKind::Cylinder: {
            const double half = 0.5 * shape_.cylinderHeight + pad;
            return clipSlab(o[2], d[2], -half, half, t0, t1) && clipRound(o, d, 2, shape_.radius + dMax_ + pad, t0, t1);
        }
        case SurfaceKind::Torus: {
            const double tube = shape_.torusMinor + dMax_ + pad;
            return clipSlab(o[2], d[2], -tube, tube, t0, t1) && clipRound(o, d, 2, shape_.torusMajor + tube, t0, t1);
        }
        case SurfaceKind::Plane: {
            const double half = 0.5 * shape_.planeSize + pad;
            return clipSlab(o[2], d[2], dMin_ - pad, dMax_ + pad, t0, t1) && clipSlab(o[0], d[0], -half, half, t0, t1) &&
                   clipSlab(o[1], d[1], -half, half, t0, t1);
        }
    }
    return false;
}

std::optional<RayHit> DisplacedSurface::intersect(const Ray& ray, const RayCastOptions& options) const {
    if (!usable_) return std::nullopt;
    for (double c : ray.origin)
        if (!std::isfinite(c)) return std::nullopt;
    for (double c : ray.direction)
        if (!std::isfinite(c)) return std::nullopt;
    if (!(length(ray.direction) > 0.0) || std::isnan(ray.tMin) || std::isnan(ray.tMax)) return std::nullopt;
    double t0 = ray.tMin, t1 = ray.tMax;
    if (!clip(ray, t0, t1) || !std::isfinite(t0) || !std::isfinite(t1)) return std::nullopt;

    const double dt = options.step > 0.0 ? options.step : defaultStep();
    const double tolerance = options.tolerance > 0.0 ? options.tolerance : 1e-10;

    // The crossing in [a, b] between two valid samples of opposite sides, refined by bisection (a keeps
    // its side), then one regula falsi step inside the final bracket.
    auto refine = [&](double a, Sample sa, double b, Sample sb) -> std::optional<RayHit> {
        const bool outsideAtA = sa.value > 0.0;
        double fa = sa.value, fb = sb.value;
        for (int i = 0; i < 200 && b - a > tolerance; ++i) {
            const double m = 0.5 * (a + b);
            if (!(m > a && m < b)) break;
            const Sample s = sample(along(ray, m));
            if (!s.valid || (s.value > 0.0) == outsideAtA) {
                a = m;
                if (s.valid) fa = s.value;
            } else {
                b = m;
                fb = s.value;
            }
        }
        double th = b;
        if (fa != fb && std::isfinite(fa) && std::isfinite(fb)) th = std::clamp(a + (b - a) * fa / (fa - fb), a, b);
        RayHit hit;
        hit.t = th;
        hit.position = along(ray, th);
        auto c = surfaceCoordinates(kind_, hit.position, shape_);
        if (!c) {
            hit.t = b;
            hit.position = along(ray, b);
            c = surfaceCoordinates(kind_, hit.position, shape_);
            if (!c) return std::nullopt;
        }
        hit.u = c->u;
        hit.v = c->v;
        hit.h = heightAt(c->u, c->v);
        hit.normal = normal(c->u, c->v);
        hit.entering = outsideAtA;
        return hit;
    };
    auto crosses = [&](const Sample& a, const Sample& b) {
        return a.valid && b.valid && (a.value > 0.0) != (b.value > 0.0) && (!options.enteringOnly || a.value > 0.0);
    };

    double t = t0;
    Sample prev = sample(along(ray, t));
    while (t < t1) {
        double advance = dt;
        if (prev.valid) {
            // Outside the shell d is 1-Lipschitz and its sign decides f's; inside, |∇f| ≤ lipschitz_.
            if (!prev.inShell) advance = std::max(dt, std::abs(prev.value));
            else if (lipschitz_ > 0.0) advance = std::max(dt, std::abs(prev.value) / lipschitz_);
        }
        const double tn = std::min(t + advance, t1);
        if (!(tn > t)) break;
        const Sample cur = sample(along(ray, tn));
        if (prev.valid != cur.valid) {
            // The step crosses the edge of the uv domain (the plane's sides, the cylinder's ends; the
            // domain is convex): the valid side's last point before the edge is one more sample.
            double a = t, b = tn;  // a on prev's side of the edge
            for (int i = 0; i < 200 && b - a > tolerance; ++i) {
                const double m = 0.5 * (a + b);
                if (!(m > a && m < b)) break;
                (sample(along(ray, m)).valid == prev.valid ? a : b) = m;
            }
            const double te = prev.valid ? a : b;
            const Sample edge = sample(along(ray, te));
            if (prev.valid && crosses(prev, edge)) return refine(t, prev, te, edge);
            if (cur.valid && crosses(edge, cur)) return refine(te, edge, tn, cur);
        } else if (crosses(prev, cur)) {
            return refine(t, prev, tn, cur);
        }
        prev = cur;
        t = tn;
    }
    return std::nullopt;
}

std::optional<RayHit> castRay(const Evaluator& evaluator, SurfaceKind kind, const SurfaceShape& shape, double heightScale,
                              std::array<double, 2> heightBounds, const Ray& ray, const RayCastOptions& options,
                              double maxFrequency) {
    return DisplacedSurface(evaluator, kind, shape, heightScale, heightBounds, maxFrequency).intersect(ray, options);
}

}  // namespace relevo
