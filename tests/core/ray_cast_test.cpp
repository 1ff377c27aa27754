// The CPU reference for rays against the displaced surface (core/ray_cast.h) and the fidelity helpers
// (core/fidelity.h): exact surface coordinates, hits on analytic offset surfaces, hits of a noise
// material that hold f = 0 and do not move at a finer step, normals against an independent gradient of
// f, and the normal comparison's statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <random>

#include "core/bounds.h"
#include "core/eval.h"
#include "core/fidelity.h"
#include "core/graph_builder.h"
#include "core/preset.h"
#include "core/ray_cast.h"
#include "core/surface.h"
#include "test_support.h"

namespace relevo {
namespace {

using Vec3 = std::array<double, 3>;
constexpr SurfaceKind kSurfaces[] = {SurfaceKind::Sphere, SurfaceKind::Cylinder, SurfaceKind::Torus, SurfaceKind::Plane};

double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 normalized(const Vec3& a) {
    const double l = norm(a);
    return {a[0] / l, a[1] / l, a[2] / l};
}
double angleRadians(const Vec3& a, const Vec3& b) { return angleDegrees(a, b) * std::numbers::pi / 180.0; }
// Distance between two values of a parameter, periodic or not.
double parameterDistance(double a, double b, bool periodic) {
    const double d = std::abs(a - b);
    return periodic ? std::min(d, 1.0 - d) : d;
}

Graph constantGraph(double c) {
    Graph g;
    GraphBuilder b(g);
    const NodeId k = b.constant(c);
    const NodeId out = b.add("output");
    b.link(k, "out", out, "displacement");
    return g;
}

Graph lumpyGraph() {
    PresetLoad load = loadPresetFile(test::sourcePath("materials/lumpy.json"));
    EXPECT_TRUE(load.preset.has_value());
    return load.preset ? load.preset->graph : Graph{};
}

// A surface with the graph's guaranteed bounds over it.
struct Material {
    Evaluator evaluator;
    GraphBounds bounds;
    DisplacedSurface surface;
    Material(const Graph& graph, SurfaceKind kind, double heightScale, const SurfaceShape& shape = {}, bool useRate = false)
        : evaluator(test::evaluatorFor(graph)),
          bounds(graphBounds(graph, evaluator.validated(), surfaceDomain(kind, shape))),
          surface(evaluator, kind, shape, heightScale, {bounds.height.lo, bounds.height.hi}, bounds.maxFrequency,
                  useRate ? bounds.rate : -1.0) {}
};

// A ray from `from` towards `to`.
Ray rayBetween(const Vec3& from, const Vec3& to) {
    Ray r;
    r.origin = from;
    r.direction = normalized(sub(to, from));
    return r;
}

// Rays from a distance of 4 in random directions towards random points near the origin.
std::vector<Ray> sphereRays(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> box(-0.9, 0.9);
    std::vector<Ray> rays;
    for (int i = 0; i < count; ++i) {
        const Vec3 from = normalized({gauss(rng), gauss(rng), gauss(rng)});
        rays.push_back(rayBetween({4 * from[0], 4 * from[1], 4 * from[2]}, {box(rng), box(rng), box(rng)}));
    }
    return rays;
}

// Rays from above (and every fourth from below) onto the plane's square.
std::vector<Ray> planeRays(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> wide(-2.0, 2.0), inner(-0.9, 0.9);
    std::vector<Ray> rays;
    for (int i = 0; i < count; ++i) {
        const double z = i % 4 == 3 ? -3.0 : 3.0;
        rays.push_back(rayBetween({wide(rng), wide(rng), z}, {inner(rng), inner(rng), 0.0}));
    }
    return rays;
}

// The independent normal: the gradient of f(X) = d − H·h by central differences in space.
Vec3 implicitNormal(const DisplacedSurface& s, const Vec3& x, double e = 1e-6) {
    Vec3 g{};
    for (std::size_t i = 0; i < 3; ++i) {
        Vec3 a = x, b = x;
        a[i] += e;
        b[i] -= e;
        g[i] = (*s.implicitValue(a) - *s.implicitValue(b)) / (2 * e);
    }
    return normalized(g);
}

// [SECTION] Coordinates

TEST(RayCastCoordinates, RoundTripOnEveryBaseSurface) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0), offset(-0.2, 0.2);
    const SurfaceShape shape;
    for (SurfaceKind kind : kSurfaces) {
        const bool periodicU = kind == SurfaceKind::Cylinder || kind == SurfaceKind::Torus;
        const bool periodicV = kind == SurfaceKind::Sphere || kind == SurfaceKind::Torus;
        for (int i = 0; i < 500; ++i) {
            double u = unit(rng);
            const double v = unit(rng);
            if (kind == SurfaceKind::Sphere) u = 0.02 + 0.96 * u;  // away from the poles
            const double d = i % 2 == 0 ? 0.0 : offset(rng);
            const SurfaceFrame f = evaluateSurface(kind, u, v, shape);
            const Vec3 x{f.position[0] + d * f.normal[0], f.position[1] + d * f.normal[1], f.position[2] + d * f.normal[2]};
            const auto c = surfaceCoordinates(kind, x, shape);
            ASSERT_TRUE(c.has_value()) << static_cast<int>(kind) << " u " << u << " v " << v;
            EXPECT_LT(parameterDistance(c->u, u, periodicU), 1e-12) << static_cast<int>(kind) << " u " << u << " v " << v;
            EXPECT_LT(parameterDistance(c->v, v, periodicV), 1e-12) << static_cast<int>(kind) << " u " << u << " v " << v;
            EXPECT_NEAR(c->d, d, 1e-12) << static_cast<int>(kind);
            EXPECT_GE(c->u, 0.0);
            EXPECT_LE(c->u, 1.0);
            EXPECT_GE(c->v, 0.0);
            EXPECT_LE(c->v, 1.0);
            if (periodicU) {
                EXPECT_LT(c->u, 1.0);
            }
            if (periodicV) {
                EXPECT_LT(c->v, 1.0);
            }
        }
    }
}

TEST(RayCastCoordinates, ConventionsAtKnownPoints) {
    const SurfaceShape shape;
    // Sphere: u = 0 is the +z pole, v = 0 the +x meridian, v = ¼ the +y one.
    auto c = surfaceCoordinates(SurfaceKind::Sphere, {0.0, 0.0, 2.0}, shape);
    EXPECT_NEAR(c->u, 0.0, 1e-15);
    EXPECT_NEAR(c->d, 1.0, 1e-15);
    c = surfaceCoordinates(SurfaceKind::Sphere, {0.0, 1.0, 0.0}, shape);
    EXPECT_NEAR(c->u, 0.5, 1e-15);
    EXPECT_NEAR(c->v, 0.25, 1e-15);
    c = surfaceCoordinates(SurfaceKind::Sphere, {0.0, -1.0, 0.0}, shape);
    EXPECT_NEAR(c->v, 0.75, 1e-15);  // wrapped into [0, 1)
    // Cylinder and plane: no surface past their ends and edges.
    EXPECT_FALSE(surfaceCoordinates(SurfaceKind::Cylinder, {1.0, 0.0, 1.01}, shape).has_value());
    EXPECT_TRUE(surfaceCoordinates(SurfaceKind::Cylinder, {1.0, 0.0, 0.99}, shape).has_value());
    EXPECT_FALSE(surfaceCoordinates(SurfaceKind::Plane, {1.01, 0.0, 0.0}, shape).has_value());
    c = surfaceCoordinates(SurfaceKind::Plane, {0.5, -0.5, 0.25}, shape);
    EXPECT_NEAR(c->u, 0.75, 1e-15);
    EXPECT_NEAR(c->v, 0.25, 1e-15);
    EXPECT_NEAR(c->d, 0.25, 1e-15);
    // Torus: v = ¼ is the top of the tube.
    c = surfaceCoordinates(SurfaceKind::Torus, {1.0, 0.0, 0.5}, shape);
    EXPECT_NEAR(c->u, 0.0, 1e-15);
    EXPECT_NEAR(c->v, 0.25, 1e-15);
    EXPECT_NEAR(c->d, 0.5 - shape.torusMinor, 1e-15);
}

// [SECTION] Hits on constant displacements: offset surfaces, known in closed form

TEST(RayCastConstant, HitsTheOffsetSurfaceWithItsNormal) {
    const double c = 0.15, heightScale = 0.8, offset = heightScale * c;
    const SurfaceShape shape;
    for (SurfaceKind kind : kSurfaces) {
        Material s(constantGraph(c), kind, heightScale, shape);
        ASSERT_TRUE(s.surface.usable());
        ASSERT_TRUE(s.surface.coordinatesUnique());
        const std::vector<Ray> rays = kind == SurfaceKind::Plane ? planeRays(40, 3) : sphereRays(40, 3);
        int hits = 0;
        for (const Ray& ray : rays) {
            const auto hit = s.surface.intersect(ray);
            if (!hit) continue;
            ++hits;
            const Vec3& x = hit->position;
            const SurfaceFrame f = evaluateSurface(kind, hit->u, hit->v, shape);
            switch (kind) {
                case SurfaceKind::Sphere: EXPECT_NEAR(norm(x), shape.radius + offset, 1e-9); break;
                case SurfaceKind::Cylinder: EXPECT_NEAR(std::hypot(x[0], x[1]), shape.radius + offset, 1e-9); break;
                case SurfaceKind::Torus:
                    EXPECT_NEAR(std::hypot(std::hypot(x[0], x[1]) - shape.torusMajor, x[2]), shape.torusMinor + offset, 1e-9);
                    break;
                case SurfaceKind::Plane: EXPECT_NEAR(x[2], offset, 1e-9); break;
            }
            EXPECT_NEAR(hit->h, c, 1e-15);
            EXPECT_LT(angleRadians(hit->normal, f.normal), 1e-8) << static_cast<int>(kind);
            EXPECT_NEAR(norm(hit->normal), 1.0, 1e-12);
            // From outside, the first crossing enters, except the cylinder seen through its open ends.
            if (kind == SurfaceKind::Sphere || kind == SurfaceKind::Torus) {
                EXPECT_TRUE(hit->entering);
            }
            if (kind == SurfaceKind::Plane) {
                EXPECT_EQ(hit->entering, ray.origin[2] > 0.0);
            }
        }
        EXPECT_GT(hits, 10) << static_cast<int>(kind);
    }
}

TEST(RayCastConstant, SphereHitsMatchTheAnalyticRaySphereIntersection) {
    const double c = 0.1;
    Material s(constantGraph(c), SurfaceKind::Sphere, 1.0);
    const double radius = 1.0 + c;
    for (const Ray& ray : sphereRays(60, 11)) {
        const Vec3& o = ray.origin;
        const Vec3& d = ray.direction;
        const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
        const double disc = b * b - (o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - radius * radius);
        const auto hit = s.surface.intersect(ray);
        if (std::abs(disc) < 1e-6) continue;  // grazing
        ASSERT_EQ(hit.has_value(), disc > 0);
        if (hit) {
            EXPECT_NEAR(hit->t, -b - std::sqrt(disc), 1e-9);
        }
    }
    // The ray's range is respected: a ray that stops short of the sphere misses it.
    Ray shortRay = rayBetween({0, 0, 4}, {0, 0, 0});
    shortRay.tMax = 2.0;
    EXPECT_FALSE(s.surface.intersect(shortRay).has_value());
    shortRay.tMax = 3.0;
    ASSERT_TRUE(s.surface.intersect(shortRay).has_value());
    EXPECT_NEAR(s.surface.intersect(shortRay)->t, 4.0 - radius, 1e-9);
}

TEST(RayCastConstant, CylinderSeenThroughItsOpenEndHitsTheInsideWall) {
    Material s(constantGraph(0.0), SurfaceKind::Cylinder, 1.0);
    // Straight down the tube, slightly tilted: it enters through the top and leaves through the wall.
    const Ray ray = rayBetween({0.0, 0.0, 3.0}, {1.0, 0.0, -0.5});
    const auto hit = s.surface.intersect(ray);
    ASSERT_TRUE(hit.has_value());
    EXPECT_FALSE(hit->entering);
    EXPECT_NEAR(std::hypot(hit->position[0], hit->position[1]), 1.0, 1e-9);
    RayCastOptions frontOnly;
    frontOnly.enteringOnly = true;
    EXPECT_FALSE(s.surface.intersect(ray, frontOnly).has_value());
}

TEST(RayCastEdges, CrossingsNextToTheDomainsEdgeAreFound) {
    // f = z exactly (h = 0), in a shell declared wider than it needs to be; a coarse step straddles the
    // plane's side and the crossing just inside it.
    const Evaluator evaluator = test::evaluatorFor(constantGraph(0.0));
    const DisplacedSurface plane(evaluator, SurfaceKind::Plane, {}, 1.0, {-0.2, 0.2});
    RayCastOptions coarse;
    coarse.step = 0.5;
    // Entering through the side x = −1, crossing z = 0 at x = −0.99.
    auto hit = plane.intersect(rayBetween({-1.5, 0.1, 0.15}, {-0.99, 0.1, 0.0}), coarse);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->position[0], -0.99, 1e-9);
    EXPECT_NEAR(hit->position[2], 0.0, 1e-9);
    // Crossing z = 0 at x = 0.999, just before leaving through the side x = 1.
    hit = plane.intersect(rayBetween({0.0, -0.3, 0.2}, {0.999, -0.3, 0.0}), coarse);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->position[0], 0.999, 1e-9);
    // Crossing z = 0 past the side: no surface there.
    EXPECT_FALSE(plane.intersect(rayBetween({0.0, -0.3, 0.2}, {1.001, -0.3, 0.0}), coarse).has_value());
}

// [SECTION] Hits on a noise material

void checkNoiseHits(SurfaceKind kind, const std::vector<Ray>& rays) {
    Material s(lumpyGraph(), kind, 1.0);
    ASSERT_TRUE(s.surface.usable());
    ASSERT_TRUE(s.surface.coordinatesUnique());
    RayCastOptions fine;
    fine.step = s.surface.defaultStep() / 2;
    int hits = 0;
    for (const Ray& ray : rays) {
        const auto hit = s.surface.intersect(ray);
        const auto finer = s.surface.intersect(ray, fine);
        ASSERT_EQ(hit.has_value(), finer.has_value());
        if (!hit) continue;
        ++hits;
        const double f = *s.surface.implicitValue(hit->position);
        EXPECT_LT(std::abs(f), 1e-8);
        EXPECT_NEAR(hit->t, finer->t, 1e-6);
        // The hit is the displaced point of its own coordinates.
        EXPECT_LT(norm(sub(s.surface.point(hit->u, hit->v), hit->position)), 1e-8);
        EXPECT_NEAR(hit->h, s.surface.height(hit->u, hit->v), 0.0);
        // (d): the normal of P's differences against the gradient of f in space.
        EXPECT_LT(angleRadians(hit->normal, implicitNormal(s.surface, hit->position)), 1e-5);
    }
    EXPECT_GT(hits, static_cast<int>(rays.size()) / 2);
}

TEST(RayCastNoise, SphereHitsAreOnTheSurfaceAndStableAtAFinerStep) { checkNoiseHits(SurfaceKind::Sphere, sphereRays(30, 5)); }

TEST(RayCastNoise, PlaneHitsAreOnTheSurfaceAndStableAtAFinerStep) { checkNoiseHits(SurfaceKind::Plane, planeRays(30, 5)); }

TEST(RayCastNoise, SphereNormalsAtThePolesAndTheSeam) {
    Material s(lumpyGraph(), SurfaceKind::Sphere, 1.0);
    const std::vector<Ray> rays = {
        rayBetween({0, 0, 4}, {0, 0, 0}),             // the u = 0 pole
        rayBetween({0.001, 0.002, -4}, {0, 0, 0}),    // beside the u = 1 pole
        rayBetween({0.2, 0.05, 4}, {0, 0, 0}),        // in the polar cap
        rayBetween({4, 1e-9, 0.3}, {0, 0, 0}),        // on the seam v = 0
        rayBetween({4, -1e-9, -0.3}, {0, 0, 0}),      // on the seam, v just below 1
    };
    for (const Ray& ray : rays) {
        const auto hit = s.surface.intersect(ray);
        ASSERT_TRUE(hit.has_value());
        EXPECT_LT(angleRadians(hit->normal, implicitNormal(s.surface, hit->position)), 1e-5)
            << "u " << hit->u << " v " << hit->v;
    }
    // The normal is continuous across the seam.
    EXPECT_LT(angleRadians(s.surface.normal(0.4, 1e-12), s.surface.normal(0.4, 1.0 - 1e-12)), 1e-8);
}

TEST(RayCastNoise, LipschitzSkippingFindsTheSameHits) {
    const Graph graph = lumpyGraph();
    Material plain(graph, SurfaceKind::Sphere, 1.0);
    Material skipping(graph, SurfaceKind::Sphere, 1.0, {}, true);
    ASSERT_TRUE(std::isfinite(skipping.bounds.rate));
    for (const Ray& ray : sphereRays(20, 17)) {
        const auto a = plain.surface.intersect(ray), b = skipping.surface.intersect(ray);
        ASSERT_EQ(a.has_value(), b.has_value());
        if (a) {
            EXPECT_NEAR(a->t, b->t, 1e-9);
        }
    }
}

// [SECTION] Fidelity: pixels, rays, read-back and comparison

glm::dmat4 orbitInverseViewProjection(double distance, double azimuth, double elevation, double aspect) {
    const double az = glm::radians(azimuth), el = glm::radians(elevation);
    const glm::dvec3 eye(distance * std::cos(el) * std::cos(az), distance * std::cos(el) * std::sin(az), distance * std::sin(el));
    const glm::dmat4 view = glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0, 0, 1));
    const glm::dmat4 projection = glm::perspective(glm::radians(40.0), aspect, 0.04, 50.0);
    return glm::inverse(projection * view);
}

TEST(FidelityPixels, RaysFollowTheGlConventions) {
    const glm::dmat4 inverse = orbitInverseViewProjection(4.0, 30.0, 25.0, 65.0 / 49.0);
    // The centre pixel of an odd-sized image looks at the target.
    const Ray centre = pixelRay(inverse, 65, 49, 32, 24);
    const double az = glm::radians(30.0), el = glm::radians(25.0);
    const Vec3 towards{-std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), -std::sin(el)};
    EXPECT_LT(angleRadians(centre.direction, towards), 1e-9);
    EXPECT_NEAR(norm(centre.direction), 1.0, 1e-12);
    // Row 0 is the bottom: its rays point lower than the top row's (z up).
    EXPECT_LT(pixelRay(inverse, 65, 49, 32, 0).direction[2], pixelRay(inverse, 65, 49, 32, 48).direction[2]);
    // Column 0 is the left: its ray leans against the camera's right vector (view direction × z).
    const Vec3 right{-std::sin(az), std::cos(az), 0.0};
    const Ray left = pixelRay(inverse, 65, 49, 0, 24);
    EXPECT_LT(left.direction[0] * right[0] + left.direction[1] * right[1], 0.0);
}

TEST(FidelityPixels, SubsetsAreDeterministic) {
    PixelSubset grid;
    grid.stride = 4;
    const auto g = selectPixels(10, 9, grid);
    const std::vector<std::array<int, 2>> expected{{2, 2}, {6, 2}, {2, 6}, {6, 6}};
    EXPECT_EQ(g, expected);

    PixelSubset random;
    random.stride = 0;
    random.count = 50;
    random.seed = 42;
    const auto a = selectPixels(30, 20, random), b = selectPixels(30, 20, random);
    EXPECT_EQ(a, b);
    ASSERT_EQ(a.size(), 50u);
    for (std::size_t i = 1; i < a.size(); ++i)  // distinct, by row then column
        EXPECT_TRUE(a[i - 1][1] < a[i][1] || (a[i - 1][1] == a[i][1] && a[i - 1][0] < a[i][0]));
    for (const auto& p : a) {
        EXPECT_TRUE(p[0] >= 0 && p[0] < 30 && p[1] >= 0 && p[1] < 20);
    }
    random.seed = 43;
    EXPECT_NE(selectPixels(30, 20, random), a);
    random.count = 1000;
    EXPECT_EQ(selectPixels(30, 20, random).size(), 600u);
}

TEST(FidelitySamples, ConstantSphereSeenByAnOrbitCamera) {
    const double c = 0.1, radius = 1.0 + c;
    Material s(constantGraph(c), SurfaceKind::Sphere, 1.0);
    const int width = 48, height = 36;
    const glm::dmat4 inverse = orbitInverseViewProjection(4.0, 30.0, 25.0, double(width) / height);
    PixelSubset subset;
    subset.stride = 3;
    const auto pixels = selectPixels(width, height, subset);
    const auto samples = castFidelitySamples(s.surface, inverse, width, height, pixels, {}, 2);
    ASSERT_EQ(samples.size(), pixels.size());
    int hits = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const FidelitySample& sample = samples[i];
        EXPECT_EQ(sample.x, pixels[i][0]);
        EXPECT_EQ(sample.y, pixels[i][1]);
        const Ray ray = pixelRay(inverse, width, height, sample.x, sample.y);
        const Vec3& o = ray.origin;
        const Vec3& d = ray.direction;
        const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
        const double disc = b * b - (o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - radius * radius);
        if (std::abs(disc) < 1e-6) continue;
        EXPECT_EQ(sample.hit, disc > 0);
        if (!sample.hit) continue;
        ++hits;
        EXPECT_NEAR(norm(sample.position), radius, 1e-9);
        EXPECT_LT(angleRadians(sample.normal, normalized(sample.position)), 1e-8);
    }
    EXPECT_GT(hits, 20);
    // One thread or several: the same samples.
    const auto single = castFidelitySamples(s.surface, inverse, width, height, pixels, {}, 1);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        EXPECT_EQ(single[i].hit, samples[i].hit);
        EXPECT_EQ(single[i].normal, samples[i].normal);
    }
}

TEST(FidelityCompare, ReadsRenderedNormalsInEitherRowOrder) {
    // A 2 × 2 RGBA image; the pixel at (1, 0) (bottom right in GL order) is background.
    const std::array<std::uint8_t, 3> up{128, 128, 255}, east{255, 128, 128};
    std::vector<std::uint8_t> bottomUp = {
        up[0], up[1], up[2], 255, 0, 0, 0, 0,                 // row y = 0
        east[0], east[1], east[2], 255, up[0], up[1], up[2], 255,  // row y = 1
    };
    const std::vector<std::array<int, 2>> pixels{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {5, 5}};
    NormalImage image{bottomUp, 2, 2};
    auto read = readRenderedNormals(image, pixels);
    ASSERT_EQ(read.size(), 5u);
    EXPECT_TRUE(read[0].hit);
    EXPECT_FALSE(read[1].hit);
    EXPECT_TRUE(read[2].hit);
    EXPECT_FALSE(read[4].hit);
    EXPECT_LT(angleDegrees(read[0].normal, {0, 0, 1}), 0.5);
    EXPECT_LT(angleDegrees(read[2].normal, {1, 0, 0}), 0.5);
    EXPECT_NEAR(norm(read[2].normal), 1.0, 1e-12);
    // The same picture stored top row first.
    std::vector<std::uint8_t> topDown(bottomUp.begin() + 8, bottomUp.end());
    topDown.insert(topDown.end(), bottomUp.begin(), bottomUp.begin() + 8);
    image.pixels = topDown;
    image.bottomRowFirst = false;
    const auto flipped = readRenderedNormals(image, pixels);
    for (std::size_t i = 0; i < read.size(); ++i) {
        EXPECT_EQ(flipped[i].hit, read[i].hit);
        EXPECT_EQ(flipped[i].normal, read[i].normal);
    }
    // 8-bit encoding of any normal decodes within half a degree.
    std::mt19937 rng(3);
    std::normal_distribution<double> gauss;
    for (int i = 0; i < 200; ++i) {
        const Vec3 n = normalized({gauss(rng), gauss(rng), gauss(rng)});
        auto code = [](double x) { return static_cast<std::uint8_t>(std::lround((x * 0.5 + 0.5) * 255.0)); };
        EXPECT_LT(angleDegrees(decodeNormal(code(n[0]), code(n[1]), code(n[2])), n), 0.5);
    }
}

// Rotates v about a unit axis by an angle (Rodrigues).
Vec3 rotate(const Vec3& v, const Vec3& axis, double degrees) {
    const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
    const double k = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
    const Vec3 x{axis[1] * v[2] - axis[2] * v[1], axis[2] * v[0] - axis[0] * v[2], axis[0] * v[1] - axis[1] * v[0]};
    Vec3 r{};
    for (std::size_t i = 0; i < 3; ++i) r[i] = v[i] * c + x[i] * s + axis[i] * k * (1 - c);
    return r;
}

TEST(FidelityCompare, AngularErrorsAndTheirStatistics) {
    std::mt19937 rng(9);
    std::normal_distribution<double> gauss;
    std::vector<FidelitySample> reference, same, rotated, graded;
    for (int i = 0; i < 21; ++i) {
        FidelitySample s;
        s.x = i;
        s.y = 2 * i;
        s.hit = true;
        s.normal = normalized({gauss(rng), gauss(rng), gauss(rng)});
        reference.push_back(s);
        same.push_back(s);
        const Vec3 axis = normalized({s.normal[1], -s.normal[0], 0.0});  // perpendicular to the normal
        FidelitySample r = s;
        r.normal = rotate(s.normal, axis, 10.0);
        rotated.push_back(r);
        r.normal = rotate(s.normal, axis, double(i + 1));  // errors 1°, 2°, …, 21°
        graded.push_back(r);
    }
    NormalComparison c = compareNormals(reference, same);
    EXPECT_EQ(c.bothHit, 21);
    EXPECT_EQ(c.max, 0.0);
    EXPECT_EQ(c.median, 0.0);

    c = compareNormals(reference, rotated);
    ASSERT_EQ(c.errorsDegrees.size(), 21u);
    for (double e : c.errorsDegrees) EXPECT_NEAR(e, 10.0, 1e-9);
    EXPECT_NEAR(c.median, 10.0, 1e-9);
    EXPECT_NEAR(c.p95, 10.0, 1e-9);
    EXPECT_NEAR(c.max, 10.0, 1e-9);

    // Paired by pixel, not by order.
    std::reverse(graded.begin(), graded.end());
    c = compareNormals(reference, graded);
    EXPECT_NEAR(c.median, 11.0, 1e-9);
    EXPECT_NEAR(c.p95, 20.0, 1e-9);  // 1 + 0.95 · 20
    EXPECT_NEAR(c.max, 21.0, 1e-9);
    EXPECT_EQ(c.pixels.front(), (std::array<int, 2>{0, 0}));

    // Pixels hit by one side only are counted, not compared.
    graded[0].hit = false;   // pixel 20: reference only
    reference[3].hit = false;  // pixel 3: render only
    graded.pop_back();         // pixel 0: unmatched
    c = compareNormals(reference, graded);
    EXPECT_EQ(c.bothHit, 18);
    EXPECT_EQ(c.referenceOnly, 1);
    EXPECT_EQ(c.renderOnly, 1);
    EXPECT_EQ(c.unmatched, 1);
}

}  // namespace
}  // namespace relevo
