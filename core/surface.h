// The parametric base surfaces (docs/THESIS.md, "Parametric surfaces"; docs/MATH.md, "Frames on a
// parametric surface"): positions, first derivatives, closed-form unit normals and their derivatives,
// with u,v in [0,1].
#pragma once

#include "core/graph.h"

#include <array>

namespace relevo {

// Sizes of the base surfaces (object units). Each surface uses only its own fields.
struct SurfaceShape {
    double radius = 1.0;          // sphere and cylinder radius
    double cylinderHeight = 2.0;  // cylinder height h (z runs from -h/2 to h/2)
    double torusMajor = 1.0;      // torus centre-line radius R
    double torusMinor = 0.35;     // torus tube radius r
    double planeSize = 2.0;       // plane side length (x, y in [-size/2, size/2])
};

// Everything is with respect to the [0,1] parameters u,v (so du, dv include the 2π / π factors).
struct SurfaceFrame {
    std::array<double, 3> position;  // S(u,v)
    std::array<double, 3> du;        // ∂S/∂u
    std::array<double, 3> dv;        // ∂S/∂v
    std::array<double, 3> normal;    // unit outward normal, closed form (exact at the sphere poles too)
    std::array<double, 3> normalDu;  // ∂N/∂u
    std::array<double, 3> normalDv;  // ∂N/∂v
};

// Mappings (s, t are the thesis's angle parameters):
//   Sphere:   s = πu,  t = 2πv: S = r (sin s cos t, sin s sin t, cos s),         N = S / r
//   Cylinder: s = 2πu, t = v:   S = (r cos s, r sin s, h t − h/2),               N = (cos s, sin s, 0)
//   Torus:    s = 2πu, t = 2πv: S = ((R + r cos t) cos s, (R + r cos t) sin s, r sin t),
//                               N = (cos t cos s, cos t sin s, sin t)
//   Plane:    S = (size (u − ½), size (v − ½), 0),                               N = (0, 0, 1)
// Orientation: for all four, du × dv points along the outward normal N wherever it is non-zero
// (sphere: du × dv = 2π² r² sin(πu) N; cylinder: 2π r h N; torus: 4π² r (R + r cos t) N with
// R > r; plane: size² N). So (u, v) is a right-handed frame seen from outside, and quad patches
// whose corners run counter-clockwise in (u, v) are counter-clockwise (front-facing) seen from outside.
// Singular points: the sphere poles (u = 0, 1) where dv = 0; N there is still the closed form.
SurfaceFrame evaluateSurface(SurfaceKind kind, double u, double v, const SurfaceShape& shape = {});

// The orthonormal frame of the base surface with the derivatives of the surface point along its unit
// directions, in closed forms that stay defined at the sphere's poles (where Su → 0 and Sv → 0).
// T = Su/|Su|, B = Sv/|Sv|, T × B = N. Moving the surface point one object unit along T moves its
// position by T, its normal by normalDt and its uv by uvDt = (1/|Su|, 0); along B likewise, with
// uvDb = (0, 1/|Sv|). uvDb is the one term that is singular (infinite) at the sphere's poles: there it
// is set to (0, 0), so a graph that reads uv is taken as not changing along B at the pole itself (it is
// genuinely not differentiable there). Closed forms (s, t as in evaluateSurface):
//   Sphere:   T = (cos s cos t, cos s sin t, −sin s), B = (−sin t, cos t, 0), N_T = T / r, N_B = B / r
//   Cylinder: T = (−sin s, cos s, 0), B = (0, 0, 1),  N_T = T / r, N_B = 0
//   Torus:    T = (−sin s, cos s, 0), B = (−sin t cos s, −sin t sin s, cos t), N_T = cos t / (R + r cos t) · T, N_B = B / r
//   Plane:    T = (1, 0, 0), B = (0, 1, 0), N_T = N_B = 0
struct SurfaceUnitFrame {
    std::array<double, 3> position;  // S(u, v)
    std::array<double, 3> tangent;   // T
    std::array<double, 3> bitangent; // B
    std::array<double, 3> normal;    // N
    std::array<double, 3> normalDt;  // ∂N along T, per object unit
    std::array<double, 3> normalDb;  // ∂N along B, per object unit
    std::array<double, 2> uvDt;      // ∂(u, v) along T, per object unit
    std::array<double, 2> uvDb;      // ∂(u, v) along B, per object unit ((0, 0) at the sphere's poles)
};
SurfaceUnitFrame evaluateUnitFrame(SurfaceKind kind, double u, double v, const SurfaceShape& shape = {});

// (|Su|, |Sv|) at (u, v): object-space length per unit of u and of v.
// Sphere (π r, 2π r sin πu), cylinder (2π r, h), torus (2π (R + r cos 2πv), 2π r), plane (size, size).
std::array<double, 2> surfaceMetric(SurfaceKind kind, double u, double v, const SurfaceShape& shape = {});

// The largest values of (|Su|, |Sv|) over the surface: the longest u and v lines, in object units.
// shaders/lib/surface.glsl's relevo_surfaceMaxSpeed is its twin.
std::array<double, 2> surfaceMaxMetric(SurfaceKind kind, const SurfaceShape& shape = {});

// Radius of a sphere about the origin that contains the whole (undisplaced) surface, for cameras.
double surfaceMaxExtent(SurfaceKind kind, const SurfaceShape& shape = {});

// Packing of the GLSL uniform `vec4 u_surfaceShape` (shaders/lib/surface.glsl); `int u_surface` is
// static_cast<int>(kind) (0 sphere, 1 cylinder, 2 torus, 3 plane):
//   Sphere   (radius, 0, 0, 0)
//   Cylinder (radius, cylinderHeight, 0, 0)
//   Torus    (torusMajor R, torusMinor r, 0, 0)
//   Plane    (planeSize, 0, 0, 0)
// i.e. x = radius / torus major R / plane size, y = cylinder height / torus minor r, z = w = 0.
std::array<float, 4> surfaceShapeUniform(SurfaceKind kind, const SurfaceShape& shape = {});

}  // namespace relevo
