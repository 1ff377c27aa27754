// CPU tests of core/surface.h: closed forms against cross products and finite differences, the thesis
// formulas at hand-computed points, orientation, metric, bounding radius and the uniform packing.
#include "core/surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace relevo {
namespace {

using Vec3 = std::array<double, 3>;

constexpr double kPi = std::numbers::pi;
constexpr std::array<SurfaceKind, 4> kAllSurfaces = {SurfaceKind::Sphere, SurfaceKind::Cylinder,
                                                     SurfaceKind::Torus, SurfaceKind::Plane};

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalize(const Vec3& a) { return scale(a, 1.0 / length(a)); }

std::string name(SurfaceKind kind) { return std::string(surfaceName(kind)); }

void expectNear(const Vec3& actual, const Vec3& expected, double tol, const std::string& what) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(actual[i], expected[i], tol) << what << " component " << i;
    }
}

SurfaceShape customShape() {
    SurfaceShape s;
    s.radius = 1.7;
    s.cylinderHeight = 3.2;
    s.torusMajor = 2.0;
    s.torusMinor = 0.6;
    s.planeSize = 5.0;
    return s;
}

// Deterministic sample points; the sphere's poles (u = 0, 1) are kept out, where dv vanishes.
std::vector<std::array<double, 2>> samplePoints() {
    std::vector<std::array<double, 2>> points;
    for (int i = 0; i <= 8; ++i) {
        for (int j = 0; j <= 8; ++j) {
            points.push_back({0.02 + 0.96 * i / 8.0, j / 8.0});
        }
    }
    std::mt19937 rng(1234u);
    std::uniform_real_distribution<double> dist(0.01, 0.99);
    for (int i = 0; i < 200; ++i) points.push_back({dist(rng), dist(rng)});
    return points;
}

TEST(Surface, ClosedFormNormalEqualsNormalizedCrossProduct) {
    for (const SurfaceShape& shape : {SurfaceShape{}, customShape()}) {
        for (SurfaceKind kind : kAllSurfaces) {
            for (const auto& [u, v] : samplePoints()) {
                const SurfaceFrame f = evaluateSurface(kind, u, v, shape);
                const Vec3 n = normalize(cross(f.du, f.dv));
                expectNear(f.normal, n, 1e-12, name(kind) + " normal at u=" + std::to_string(u) +
                                                   " v=" + std::to_string(v));
                EXPECT_NEAR(length(f.normal), 1.0, 1e-14) << name(kind);
            }
        }
    }
}

TEST(Surface, NormalHasUnitLengthEverywhereIncludingThePoles) {
    for (SurfaceKind kind : kAllSurfaces) {
        for (int i = 0; i <= 20; ++i) {
            for (int j = 0; j <= 20; ++j) {
                const SurfaceFrame f = evaluateSurface(kind, i / 20.0, j / 20.0, customShape());
                EXPECT_NEAR(length(f.normal), 1.0, 1e-14) << name(kind);
            }
        }
    }
}

TEST(Surface, DerivativesMatchCentralFiniteDifferences) {
    const double eps = 1e-5;
    for (const SurfaceShape& shape : {SurfaceShape{}, customShape()}) {
        for (SurfaceKind kind : kAllSurfaces) {
            for (const auto& [u, v] : samplePoints()) {
                const SurfaceFrame f = evaluateSurface(kind, u, v, shape);
                const SurfaceFrame up = evaluateSurface(kind, u + eps, v, shape);
                const SurfaceFrame um = evaluateSurface(kind, u - eps, v, shape);
                const SurfaceFrame vp = evaluateSurface(kind, u, v + eps, shape);
                const SurfaceFrame vm = evaluateSurface(kind, u, v - eps, shape);
                const std::string at = name(kind) + " at u=" + std::to_string(u) + " v=" + std::to_string(v);
                expectNear(f.du, scale(sub(up.position, um.position), 0.5 / eps), 1e-6, at + " du");
                expectNear(f.dv, scale(sub(vp.position, vm.position), 0.5 / eps), 1e-6, at + " dv");
                expectNear(f.normalDu, scale(sub(up.normal, um.normal), 0.5 / eps), 1e-6, at + " normalDu");
                expectNear(f.normalDv, scale(sub(vp.normal, vm.normal), 0.5 / eps), 1e-6, at + " normalDv");
            }
        }
    }
}

TEST(Surface, NormalDerivativesAreTangent) {
    for (SurfaceKind kind : kAllSurfaces) {
        for (const auto& [u, v] : samplePoints()) {
            const SurfaceFrame f = evaluateSurface(kind, u, v, customShape());
            EXPECT_NEAR(dot(f.normal, f.normalDu), 0.0, 1e-12) << name(kind);
            EXPECT_NEAR(dot(f.normal, f.normalDv), 0.0, 1e-12) << name(kind);
        }
    }
}

// du × dv must point outward: away from the centre (sphere), the axis (cylinder), the tube's centre
// line (torus), and along +z (plane). Then ccw quads in (u, v) are front-facing from outside.
TEST(Surface, CrossProductOfDerivativesPointsOutward) {
    for (const SurfaceShape& shape : {SurfaceShape{}, customShape()}) {
        for (const auto& [u, v] : samplePoints()) {
            const SurfaceFrame s = evaluateSurface(SurfaceKind::Sphere, u, v, shape);
            EXPECT_GT(dot(cross(s.du, s.dv), s.position), 0.0);

            const SurfaceFrame c = evaluateSurface(SurfaceKind::Cylinder, u, v, shape);
            EXPECT_GT(dot(cross(c.du, c.dv), Vec3{c.position[0], c.position[1], 0.0}), 0.0);

            const SurfaceFrame t = evaluateSurface(SurfaceKind::Torus, u, v, shape);
            const double a = 2.0 * kPi * u;
            const Vec3 centre = {shape.torusMajor * std::cos(a), shape.torusMajor * std::sin(a), 0.0};
            EXPECT_GT(dot(cross(t.du, t.dv), sub(t.position, centre)), 0.0);

            const SurfaceFrame p = evaluateSurface(SurfaceKind::Plane, u, v, shape);
            EXPECT_GT(cross(p.du, p.dv)[2], 0.0);
        }
    }
}

TEST(Surface, ThesisFormulasAtHandComputedPoints) {
    const SurfaceShape sh = customShape();
    const double r = sh.radius, h = sh.cylinderHeight, R = sh.torusMajor, tr = sh.torusMinor, size = sh.planeSize;
    const double tol = 1e-14 * 10.0;

    // Sphere: s = πu, t = 2πv.
    expectNear(evaluateSurface(SurfaceKind::Sphere, 0.5, 0.0, sh).position, {r, 0, 0}, tol, "sphere equator");
    expectNear(evaluateSurface(SurfaceKind::Sphere, 0.5, 0.25, sh).position, {0, r, 0}, tol, "sphere v=1/4");
    expectNear(evaluateSurface(SurfaceKind::Sphere, 0.5, 0.5, sh).position, {-r, 0, 0}, tol, "sphere v=1/2");
    expectNear(evaluateSurface(SurfaceKind::Sphere, 0.0, 0.3, sh).position, {0, 0, r}, tol, "north pole");
    expectNear(evaluateSurface(SurfaceKind::Sphere, 1.0, 0.3, sh).position, {0, 0, -r}, tol, "south pole");
    expectNear(evaluateSurface(SurfaceKind::Sphere, 0.25, 0.0, sh).position,
               {r * std::sqrt(0.5), 0, r * std::sqrt(0.5)}, tol, "sphere u=1/4");
    {
        // At the poles dv = 0 but the closed-form normal is still S / r.
        const SurfaceFrame pole = evaluateSurface(SurfaceKind::Sphere, 0.0, 0.7, sh);
        expectNear(pole.normal, {0, 0, 1}, tol, "pole normal");
        EXPECT_NEAR(length(pole.dv), 0.0, 1e-14);
        const SurfaceFrame eq = evaluateSurface(SurfaceKind::Sphere, 0.5, 0.0, sh);
        expectNear(eq.normal, {1, 0, 0}, tol, "equator normal");
        expectNear(eq.du, {0, 0, -kPi * r}, tol, "equator du");
        expectNear(eq.dv, {0, 2 * kPi * r, 0}, tol, "equator dv");
    }

    // Cylinder: s = 2πu, t = v.
    expectNear(evaluateSurface(SurfaceKind::Cylinder, 0.0, 0.0, sh).position, {r, 0, -0.5 * h}, tol, "cyl 0,0");
    expectNear(evaluateSurface(SurfaceKind::Cylinder, 0.25, 1.0, sh).position, {0, r, 0.5 * h}, tol, "cyl 1/4,1");
    expectNear(evaluateSurface(SurfaceKind::Cylinder, 0.5, 0.5, sh).position, {-r, 0, 0}, tol, "cyl 1/2,1/2");
    expectNear(evaluateSurface(SurfaceKind::Cylinder, 0.5, 0.5, sh).normal, {-1, 0, 0}, tol, "cyl normal");
    expectNear(evaluateSurface(SurfaceKind::Cylinder, 0.0, 0.5, sh).du, {0, 2 * kPi * r, 0}, tol, "cyl du");
    expectNear(evaluateSurface(SurfaceKind::Cylinder, 0.0, 0.5, sh).dv, {0, 0, h}, tol, "cyl dv");

    // Torus: s = 2πu, t = 2πv.
    expectNear(evaluateSurface(SurfaceKind::Torus, 0.0, 0.0, sh).position, {R + tr, 0, 0}, tol, "torus outer");
    expectNear(evaluateSurface(SurfaceKind::Torus, 0.0, 0.25, sh).position, {R, 0, tr}, tol, "torus top");
    expectNear(evaluateSurface(SurfaceKind::Torus, 0.0, 0.5, sh).position, {R - tr, 0, 0}, tol, "torus inner");
    expectNear(evaluateSurface(SurfaceKind::Torus, 0.0, 0.5, sh).normal, {-1, 0, 0}, tol, "torus inner normal");
    expectNear(evaluateSurface(SurfaceKind::Torus, 0.25, 0.0, sh).position, {0, R + tr, 0}, tol, "torus u=1/4");
    expectNear(evaluateSurface(SurfaceKind::Torus, 0.0, 0.75, sh).normal, {0, 0, -1}, tol, "torus bottom normal");

    // Plane.
    expectNear(evaluateSurface(SurfaceKind::Plane, 0.5, 0.5, sh).position, {0, 0, 0}, tol, "plane centre");
    expectNear(evaluateSurface(SurfaceKind::Plane, 1.0, 0.0, sh).position, {0.5 * size, -0.5 * size, 0}, tol,
               "plane corner");
    expectNear(evaluateSurface(SurfaceKind::Plane, 0.3, 0.9, sh).normal, {0, 0, 1}, tol, "plane normal");
}

TEST(Surface, DefaultShapeIsTheDocumentedOne) {
    const SurfaceShape s;
    EXPECT_EQ(s.radius, 1.0);
    EXPECT_EQ(s.cylinderHeight, 2.0);
    EXPECT_EQ(s.torusMajor, 1.0);
    EXPECT_EQ(s.torusMinor, 0.35);
    EXPECT_EQ(s.planeSize, 2.0);
    expectNear(evaluateSurface(SurfaceKind::Sphere, 0.5, 0.0).position, {1, 0, 0}, 1e-15, "default sphere");
}

TEST(Surface, MetricMatchesClosedFormsAndDerivativeLengths) {
    const SurfaceShape sh = customShape();
    for (const auto& [u, v] : samplePoints()) {
        const auto sphere = surfaceMetric(SurfaceKind::Sphere, u, v, sh);
        EXPECT_NEAR(sphere[0], kPi * sh.radius, 1e-12);
        EXPECT_NEAR(sphere[1], 2 * kPi * sh.radius * std::sin(kPi * u), 1e-12);
        const auto cyl = surfaceMetric(SurfaceKind::Cylinder, u, v, sh);
        EXPECT_NEAR(cyl[0], 2 * kPi * sh.radius, 1e-12);
        EXPECT_NEAR(cyl[1], sh.cylinderHeight, 1e-12);
        const auto torus = surfaceMetric(SurfaceKind::Torus, u, v, sh);
        EXPECT_NEAR(torus[0], 2 * kPi * (sh.torusMajor + sh.torusMinor * std::cos(2 * kPi * v)), 1e-12);
        EXPECT_NEAR(torus[1], 2 * kPi * sh.torusMinor, 1e-12);
        const auto plane = surfaceMetric(SurfaceKind::Plane, u, v, sh);
        EXPECT_NEAR(plane[0], sh.planeSize, 1e-12);
        EXPECT_NEAR(plane[1], sh.planeSize, 1e-12);
        for (SurfaceKind kind : kAllSurfaces) {
            const SurfaceFrame f = evaluateSurface(kind, u, v, sh);
            const auto m = surfaceMetric(kind, u, v, sh);
            EXPECT_NEAR(m[0], length(f.du), 1e-12) << name(kind);
            EXPECT_NEAR(m[1], length(f.dv), 1e-12) << name(kind);
        }
    }
    // Default unit sphere at the equator: |Su| = π, |Sv| = 2π.
    const auto eq = surfaceMetric(SurfaceKind::Sphere, 0.5, 0.1);
    EXPECT_NEAR(eq[0], kPi, 1e-15);
    EXPECT_NEAR(eq[1], 2 * kPi, 1e-15);
}

TEST(Surface, MaxExtentBoundsTheSurfaceTightly) {
    for (const SurfaceShape& shape : {SurfaceShape{}, customShape()}) {
        for (SurfaceKind kind : kAllSurfaces) {
            const double extent = surfaceMaxExtent(kind, shape);
            double farthest = 0.0;
            for (int i = 0; i <= 64; ++i) {
                for (int j = 0; j <= 64; ++j) {
                    const SurfaceFrame f = evaluateSurface(kind, i / 64.0, j / 64.0, shape);
                    farthest = std::max(farthest, length(f.position));
                }
            }
            EXPECT_LE(farthest, extent * (1.0 + 1e-12)) << name(kind);
            EXPECT_NEAR(farthest, extent, 1e-12 * extent) << name(kind);  // grid hits the extreme points
        }
    }
    EXPECT_DOUBLE_EQ(surfaceMaxExtent(SurfaceKind::Sphere), 1.0);
    EXPECT_DOUBLE_EQ(surfaceMaxExtent(SurfaceKind::Cylinder), std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(surfaceMaxExtent(SurfaceKind::Torus), 1.35);
    EXPECT_DOUBLE_EQ(surfaceMaxExtent(SurfaceKind::Plane), std::sqrt(2.0));
}

TEST(Surface, ShapeUniformPacking) {
    const SurfaceShape sh = customShape();
    const auto f = [](double d) { return static_cast<float>(d); };
    EXPECT_EQ(surfaceShapeUniform(SurfaceKind::Sphere, sh), (std::array<float, 4>{f(sh.radius), 0, 0, 0}));
    EXPECT_EQ(surfaceShapeUniform(SurfaceKind::Cylinder, sh),
              (std::array<float, 4>{f(sh.radius), f(sh.cylinderHeight), 0, 0}));
    EXPECT_EQ(surfaceShapeUniform(SurfaceKind::Torus, sh),
              (std::array<float, 4>{f(sh.torusMajor), f(sh.torusMinor), 0, 0}));
    EXPECT_EQ(surfaceShapeUniform(SurfaceKind::Plane, sh), (std::array<float, 4>{f(sh.planeSize), 0, 0, 0}));
    // u_surface is the SurfaceKind's index.
    EXPECT_EQ(static_cast<int>(SurfaceKind::Sphere), 0);
    EXPECT_EQ(static_cast<int>(SurfaceKind::Cylinder), 1);
    EXPECT_EQ(static_cast<int>(SurfaceKind::Torus), 2);
    EXPECT_EQ(static_cast<int>(SurfaceKind::Plane), 3);
}

}  // namespace
}  // namespace relevo
