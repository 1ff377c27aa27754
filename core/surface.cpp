// Closed-form frames of the parametric base surfaces; see surface.h for the mappings and orientation.
#include "core/surface.h"

#include <cmath>
#include <numbers>

namespace relevo {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

SurfaceFrame evaluateSurface(SurfaceKind kind, double u, double v, const SurfaceShape& shape) {
    SurfaceFrame f{};
    switch (kind) {
        case SurfaceKind::Sphere: {
            const double r = shape.radius;
            const double s = kPi * u, t = kTwoPi * v;
            const double ss = std::sin(s), cs = std::cos(s), st = std::sin(t), ct = std::cos(t);
            f.normal = {ss * ct, ss * st, cs};
            f.position = {r * f.normal[0], r * f.normal[1], r * f.normal[2]};
            // ∂N/∂s = (cos s cos t, cos s sin t, −sin s), ∂N/∂t = (−sin s sin t, sin s cos t, 0).
            f.normalDu = {kPi * cs * ct, kPi * cs * st, -kPi * ss};
            f.normalDv = {-kTwoPi * ss * st, kTwoPi * ss * ct, 0.0};
            f.du = {r * f.normalDu[0], r * f.normalDu[1], r * f.normalDu[2]};
            f.dv = {r * f.normalDv[0], r * f.normalDv[1], r * f.normalDv[2]};
            break;
        }
        case SurfaceKind::Cylinder: {
            const double r = shape.radius, h = shape.cylinderHeight;
            const double s = kTwoPi * u;
            const double ss = std::sin(s), cs = std::cos(s);
            f.position = {r * cs, r * ss, h * v - 0.5 * h};
            f.du = {-kTwoPi * r * ss, kTwoPi * r * cs, 0.0};
            f.dv = {0.0, 0.0, h};
            f.normal = {cs, ss, 0.0};
            f.normalDu = {-kTwoPi * ss, kTwoPi * cs, 0.0};
            f.normalDv = {0.0, 0.0, 0.0};
            break;
        }
        case SurfaceKind::Torus: {
            const double R = shape.torusMajor, r = shape.torusMinor;
            const double s = kTwoPi * u, t = kTwoPi * v;
            const double ss = std::sin(s), cs = std::cos(s), st = std::sin(t), ct = std::cos(t);
            const double w = R + r * ct;
            f.position = {w * cs, w * ss, r * st};
            f.du = {-kTwoPi * w * ss, kTwoPi * w * cs, 0.0};
            f.dv = {-kTwoPi * r * st * cs, -kTwoPi * r * st * ss, kTwoPi * r * ct};
            f.normal = {ct * cs, ct * ss, st};
            f.normalDu = {-kTwoPi * ct * ss, kTwoPi * ct * cs, 0.0};
            f.normalDv = {-kTwoPi * st * cs, -kTwoPi * st * ss, kTwoPi * ct};
            break;
        }
        case SurfaceKind::Plane: {
            const double size = shape.planeSize;
            f.position = {size * (u - 0.5), size * (v - 0.5), 0.0};
            f.du = {size, 0.0, 0.0};
            f.dv = {0.0, size, 0.0};
            f.normal = {0.0, 0.0, 1.0};
            f.normalDu = {0.0, 0.0, 0.0};
            f.normalDv = {0.0, 0.0, 0.0};
            break;
        }
    }
    return f;
}

namespace {

// 1/x, and 0 where x is 0 (the sphere's poles: see SurfaceUnitFrame::uvDb).
double inverseOrZero(double x) { return x != 0.0 ? 1.0 / x : 0.0; }

}  // namespace

SurfaceUnitFrame evaluateUnitFrame(SurfaceKind kind, double u, double v, const SurfaceShape& shape) {
    const SurfaceFrame base = evaluateSurface(kind, u, v, shape);
    const auto metric = surfaceMetric(kind, u, v, shape);
    SurfaceUnitFrame f{};
    f.position = base.position;
    f.normal = base.normal;
    f.uvDt = {inverseOrZero(metric[0]), 0.0};
    f.uvDb = {0.0, inverseOrZero(metric[1])};
    auto scaled = [](const std::array<double, 3>& a, double k) { return std::array<double, 3>{a[0] * k, a[1] * k, a[2] * k}; };
    switch (kind) {
        case SurfaceKind::Sphere: {
            const double r = shape.radius;
            const double s = kPi * u, t = kTwoPi * v;
            const double ss = std::sin(s), cs = std::cos(s), st = std::sin(t), ct = std::cos(t);
            f.tangent = {cs * ct, cs * st, -ss};
            f.bitangent = {-st, ct, 0.0};
            f.normalDt = scaled(f.tangent, 1.0 / r);
            f.normalDb = scaled(f.bitangent, 1.0 / r);
            break;
        }
        case SurfaceKind::Cylinder: {
            const double s = kTwoPi * u;
            f.tangent = {-std::sin(s), std::cos(s), 0.0};
            f.bitangent = {0.0, 0.0, 1.0};
            f.normalDt = scaled(f.tangent, 1.0 / shape.radius);
            f.normalDb = {0.0, 0.0, 0.0};
            break;
        }
        case SurfaceKind::Torus: {
            const double R = shape.torusMajor, r = shape.torusMinor;
            const double s = kTwoPi * u, t = kTwoPi * v;
            const double ss = std::sin(s), cs = std::cos(s), st = std::sin(t), ct = std::cos(t);
            f.tangent = {-ss, cs, 0.0};
            f.bitangent = {-st * cs, -st * ss, ct};
            f.normalDt = scaled(f.tangent, ct / (R + r * ct));
            f.normalDb = scaled(f.bitangent, 1.0 / r);
            break;
        }
        case SurfaceKind::Plane: {
            f.tangent = {1.0, 0.0, 0.0};
            f.bitangent = {0.0, 1.0, 0.0};
            f.normalDt = {0.0, 0.0, 0.0};
            f.normalDb = {0.0, 0.0, 0.0};
            break;
        }
    }
    return f;
}

std::array<double, 2> surfaceMetric(SurfaceKind kind, double u, double v, const SurfaceShape& shape) {
    switch (kind) {
        case SurfaceKind::Sphere:
            return {kPi * shape.radius, kTwoPi * shape.radius * std::abs(std::sin(kPi * u))};
        case SurfaceKind::Cylinder:
            return {kTwoPi * shape.radius, std::abs(shape.cylinderHeight)};
        case SurfaceKind::Torus:
            return {kTwoPi * std::abs(shape.torusMajor + shape.torusMinor * std::cos(kTwoPi * v)),
                    kTwoPi * std::abs(shape.torusMinor)};
        case SurfaceKind::Plane:
            return {std::abs(shape.planeSize), std::abs(shape.planeSize)};
    }
    return {0.0, 0.0};
}

std::array<double, 2> surfaceMaxMetric(SurfaceKind kind, const SurfaceShape& shape) {
    switch (kind) {
        case SurfaceKind::Sphere: return {kPi * std::abs(shape.radius), kTwoPi * std::abs(shape.radius)};
        case SurfaceKind::Cylinder: return {kTwoPi * std::abs(shape.radius), std::abs(shape.cylinderHeight)};
        case SurfaceKind::Torus:
            return {kTwoPi * (std::abs(shape.torusMajor) + std::abs(shape.torusMinor)), kTwoPi * std::abs(shape.torusMinor)};
        case SurfaceKind::Plane: return {std::abs(shape.planeSize), std::abs(shape.planeSize)};
    }
    return {0.0, 0.0};
}

double surfaceMaxExtent(SurfaceKind kind, const SurfaceShape& shape) {
    switch (kind) {
        case SurfaceKind::Sphere:
            return std::abs(shape.radius);
        case SurfaceKind::Cylinder:
            return std::hypot(shape.radius, 0.5 * shape.cylinderHeight);
        case SurfaceKind::Torus:
            return std::abs(shape.torusMajor) + std::abs(shape.torusMinor);
        case SurfaceKind::Plane:
            return std::abs(shape.planeSize) * std::numbers::sqrt2 * 0.5;
    }
    return 0.0;
}

std::array<float, 4> surfaceShapeUniform(SurfaceKind kind, const SurfaceShape& shape) {
    switch (kind) {
        case SurfaceKind::Sphere:
            return {static_cast<float>(shape.radius), 0.0f, 0.0f, 0.0f};
        case SurfaceKind::Cylinder:
            return {static_cast<float>(shape.radius), static_cast<float>(shape.cylinderHeight), 0.0f, 0.0f};
        case SurfaceKind::Torus:
            return {static_cast<float>(shape.torusMajor), static_cast<float>(shape.torusMinor), 0.0f, 0.0f};
        case SurfaceKind::Plane:
            return {static_cast<float>(shape.planeSize), 0.0f, 0.0f, 0.0f};
    }
    return {0.0f, 0.0f, 0.0f, 0.0f};
}

}  // namespace relevo
