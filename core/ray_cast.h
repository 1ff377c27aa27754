// The CPU reference for rays against the true displaced surface P(u, v) = S(u, v) + H · h(u, v) · N(u, v)
// (core/surface.h, core/eval.h): first hits and exact normals, in double precision and object space.
// It is the truth that GPU renders (tessellated and POM) are compared against (core/fidelity.h).
//
// Method. Near each base surface every point X has surface coordinates (u, v, d): X = S(u, v) + d · N(u, v)
// (surfaceCoordinates). Then X lies on the displaced surface exactly when f(X) = d − H · h(u, v) = 0, with
// f > 0 outside (on N's side) and f < 0 inside. A ray is clipped to a convex volume that holds the shell
// d ∈ [H·lo, H·hi] ([lo, hi]: guaranteed bounds of h, core/bounds.h), marched at a fixed step (inside the
// shell; outside it the sign of f is known from d alone and the march skips ahead by the distance to the
// shell), and the first sign change of f is refined by bisection.
//
// Limits: the shell must lie where the coordinates are unique (coordinatesUnique()): sphere and cylinder
// r + min(H·lo, H·hi) > 0; torus r + min(H·lo, H·hi) > 0 and r + max(H·lo, H·hi) < R; the plane always.
// Outside that the surface may fold over itself and only the sheet nearest the base surface is seen. A
// march at a fixed step can miss two crossings closer together than the step (a ray grazing a bump);
// with a finite Lipschitz rate of h the march only ever steps further where f provably keeps its sign.
#pragma once

#include <array>
#include <limits>
#include <optional>

#include "core/eval.h"
#include "core/graph.h"
#include "core/surface.h"

namespace relevo {

// (u, v) of the base surface and the signed distance d along its normal N(u, v) (object units).
struct SurfaceCoordinates {
    double u = 0.0;
    double v = 0.0;
    double d = 0.0;
};

// The exact inverse of X = S(u, v) + d · N(u, v) (core/surface.h's mappings, periodic parameters wrapped
// to [0, 1)):
//   Sphere:   u = atan2(√(x² + y²), z) / π (= acos(z / |X|) / π), v = atan2(y, x) / 2π,  d = |X| − r
//   Cylinder: u = atan2(y, x) / 2π, v = (z + h/2) / h,                               d = √(x² + y²) − r
//   Torus:    u = atan2(y, x) / 2π, v = atan2(z, ρ − R) / 2π with ρ = √(x² + y²),    d = √((ρ − R)² + z²) − r
//   Plane:    u = x / size + ½, v = y / size + ½,                                    d = z
// Empty where there is no surface: the cylinder outside v ∈ [0, 1], the plane outside [0, 1]². On the
// axes and centres (sphere centre, cylinder axis, torus centre circle) the angles read 0.
std::optional<SurfaceCoordinates> surfaceCoordinates(SurfaceKind kind, const std::array<double, 3>& x,
                                                     const SurfaceShape& shape = {});

struct Ray {
    std::array<double, 3> origin{0.0, 0.0, 0.0};
    std::array<double, 3> direction{0.0, 0.0, -1.0};  // unit length
    double tMin = 0.0;                                 // the hit's t lies in [tMin, tMax]
    double tMax = std::numeric_limits<double>::infinity();
};

struct RayHit {
    double t = 0.0;                           // origin + t · direction is the hit
    std::array<double, 3> position{};         // origin + t · direction
    double u = 0.0, v = 0.0;                  // surface coordinates of the hit
    double h = 0.0;                           // the graph's displacement there (before H)
    std::array<double, 3> normal{};           // unit normal of the displaced surface, outward (DisplacedSurface::normal)
    bool entering = true;                     // f went from + to − (the ray came from N's side: a front face)
};

struct RayCastOptions {
    double step = 0.0;        // march step along the ray inside the shell (object units); ≤ 0: defaultStep()
    double tolerance = 1e-10; // bisection stops once the bracket in t is narrower
    double normalStep = 0.0;  // unused: the hit's normal is exact (DisplacedSurface::normal); kept so callers compile
    bool enteringOnly = false;  // only + → − crossings (front faces); the renderers draw both faces
};

// One displaced surface: the graph's evaluator (kept by reference: it must outlive this object), the
// base surface, H and bounds of h. Every member is const and thread-safe (the evaluator's evaluate is).
class DisplacedSurface {
public:
    // heightBounds: guaranteed [lo, hi] of h over the surface (GraphBounds::height). maxFrequency: h's
    // highest frequency, cycles per object unit (GraphBounds::maxFrequency; 0 or inf: unknown). heightRate:
    // Lipschitz bound of h along the surface (GraphBounds::rate; < 0 or inf: unknown) — it only lets the
    // march step further where f cannot change sign, and never changes which crossing is found first.
    DisplacedSurface(const Evaluator& evaluator, SurfaceKind kind, const SurfaceShape& shape, double heightScale,
                     std::array<double, 2> heightBounds, double maxFrequency = 0.0, double heightRate = -1.0);

    // Finite H and bounds with lo ≤ hi: intersect() answers nothing otherwise.
    bool usable() const { return usable_; }
    bool coordinatesUnique() const;  // the shell lies where surfaceCoordinates is one to one (see above)

    SurfaceKind kind() const { return kind_; }
    const SurfaceShape& shape() const { return shape_; }
    double heightScale() const { return heightScale_; }
    std::array<double, 2> shell() const { return {dMin_, dMax_}; }  // [min, max] of H·h: the range of d on the surface

    // min(shell thickness / 64, 0.25 / maxFrequency, extent / 256), extent = surfaceMaxExtent + max |d|;
    // terms that are zero or unknown drop out.
    double defaultStep() const;
    // min(1e-5 · extent, 1e-3 / (2π · maxFrequency)): small against the features, large against rounding.
    double defaultNormalStep() const;

    double height(double u, double v) const;                   // h at S(u, v) (periodic parameters wrapped)
    std::array<double, 3> point(double u, double v) const;     // P(u, v)
    // f(X) = d − H · h(u, v) at X's coordinates; empty where there is no surface.
    std::optional<double> implicitValue(const std::array<double, 3>& x) const;
    // The exact unit normal of P at (u, v), periodic parameters wrapped: P_T × P_B normalised, with
    // P_T = T + H (h_T N + h N_T) and P_B likewise along the unit frame (T, B, N) of the base surface
    // (evaluateUnitFrame) and h_T, h_B the graph's forward-mode derivatives (Evaluator::evaluateJet).
    // Defined at the sphere's poles too (docs/MATH.md, "Derivatives of the node library and the exact
    // displaced normal"). Its orientation is N's side (T × B = N). N where the cross product is 0 or not finite.
    std::array<double, 3> normal(double u, double v) const;
    // The same normal by 4th-order central differences of P (step `step` object units, ≤ 0:
    // defaultNormalStep()): the independent check of normal(). At the sphere's polar caps (sin πu < 0.1)
    // the differences are taken in a local chart of directions around N instead.
    std::array<double, 3> differenceNormal(double u, double v, double step = 0.0) const;

    // The first crossing of the displaced surface along the ray within [tMin, tMax].
    std::optional<RayHit> intersect(const Ray& ray, const RayCastOptions& options = {}) const;

private:
    struct Sample {
        bool valid = false;  // there is surface at this point
        double value = 0.0;  // f, or a value of f's sign (d − dMax_ > 0, d − dMin_ < 0) outside the shell
        bool inShell = false;
    };
    Sample sample(const std::array<double, 3>& x) const;
    double heightAt(double u, double v) const;  // h with u, v as given (already wrapped)
    std::array<double, 3> pointAt(double u, double v) const;
    std::array<double, 3> polarCapNormal(double u, double v, double step) const;
    bool clip(const Ray& ray, double& t0, double& t1) const;  // the ray's part inside a volume holding the shell

    const Evaluator* evaluator_;
    SurfaceKind kind_;
    SurfaceShape shape_;
    double heightScale_;
    double lo_, hi_;
    double maxFrequency_;
    double dMin_ = 0.0, dMax_ = 0.0;  // the shell: d ∈ [dMin_, dMax_] on the surface
    double lipschitz_ = 0.0;          // bound on |∇f| inside the shell; 0: unknown
    bool usable_ = false;
};

// One ray, without keeping a DisplacedSurface.
std::optional<RayHit> castRay(const Evaluator& evaluator, SurfaceKind kind, const SurfaceShape& shape, double heightScale,
                              std::array<double, 2> heightBounds, const Ray& ray, const RayCastOptions& options = {},
                              double maxFrequency = 0.0);

}  // namespace relevo
