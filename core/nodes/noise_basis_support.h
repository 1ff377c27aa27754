// Shared pieces of the noise-basis node types (core/nodes/gradient_noise_nodes.cpp,
// core/nodes/cellular_nodes.cpp): parameter handles resolved once per definition, bounds helpers.
#pragma once
#include <cmath>
#include <limits>

#include "core/node_builders.h"

namespace relevo::noise_basis {

// Whether every component of a point's bounds (within its type's dimension) is bounded: noise of an
// unbounded (possibly infinite) point may be NaN, so its bounds are then unknown.
inline bool pointBounded(const ValueBounds& p) {
    for (int i = 0; i < dimension(p.type); ++i)
        if (!p[i].bounded()) return false;
    return true;
}

inline ValueBounds unknownBounds(PinType type = PinType::Float) {
    ValueBounds v;
    v.type = type;
    for (int i = 0; i < dimension(type); ++i) v[i] = Interval::entire();
    v.rate = std::numeric_limits<double>::infinity();
    v.frequency = std::numeric_limits<double>::infinity();
    return v;
}

// amplitude · [lo, hi] (widened by a relative 1e-9 for the evaluator's rounding), with the Lipschitz
// rate |amplitude| · frequency · gradientBound · p.rate.
inline ValueBounds scaledRange(const ValueBounds& p, double lo, double hi, double amplitude, double frequency,
                               double gradientBound) {
    if (!pointBounded(p)) return unknownBounds();
    ValueBounds v;
    const double slack = 1e-9 * std::max(std::abs(lo), std::abs(hi));
    v[0] = Interval::point(amplitude) * Interval{lo - slack, hi + slack};
    v.rate = rateProduct(std::abs(amplitude) * frequency * gradientBound, p.rate);
    v.frequency = amplitude == 0.0 ? 0.0 : rateProduct(frequency, p.rate);
    return v;
}

}  // namespace relevo::noise_basis
