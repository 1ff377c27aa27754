// Colour ramps and float curves: the remapping a user draws (Blender's Color Ramp and Float Curve).
// The double-precision reference of shaders/lib/ramp_curve.glsl; both take their stops or points in
// order (validation checks it: core/nodes/ramp_nodes.cpp).
#pragma once
#include <array>
#include <span>

namespace relevo {

using Rgb = std::array<double, 3>;

struct RampStop {
    double position = 0.0;
    Rgb color{0, 0, 0};
};
enum class RampInterpolation { Linear = 0, Constant = 1, Ease = 2 };

// The ramp's colour at t and its derivative d colour / dt. Before the first stop the first colour,
// after the last the last; between stops i and i + 1 (p_i ≤ t < p_{i+1}) constant c_i, linear, or ease
// (smoothstep weights). At a stop the derivative is the segment's to its right.
Rgb rampColor(std::span<const RampStop> stops, RampInterpolation interpolation, double t, Rgb* slope = nullptr);

struct CurvePoint {
    double x = 0.0, y = 0.0;
};

// The monotone cubic through the points (x strictly increasing), constant beyond the ends, and its
// derivative. Tangents are Fritsch–Butland's (the harmonic mean of the neighbouring secants, 0 at a
// turn; the secant at the ends), so each segment stays between its two points' y: the curve never
// overshoots the values the user drew.
double curveValue(std::span<const CurvePoint> points, double x, double* slope = nullptr);
// A bound on |d curve / dx| over every x: on a segment of rise Δy over Δx with end tangents m0, m1 the
// Hermite basis' derivatives give at most 1.5 |Δy| / Δx + |m0| + |m1|.
double curveSlopeBound(std::span<const CurvePoint> points);

}  // namespace relevo
