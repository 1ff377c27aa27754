// The bounds rules of the input, math, vector and image nodes, which node_library.cpp attaches to
// their definitions (the noise nodes' rules are in noise_bounds.h). docs/MATH.md "Interval analysis
// of a graph" tabulates them. Inputs arrive converted to the pins' types, as in the evaluator.
#pragma once
#include <array>

#include "core/bounds.h"

namespace relevo {

// A surface-point input (position, uv, normal): the domain's boxes and rate.
ValueBounds surfaceInputBounds(PinType type, const Interval* components, double rate);

// Componentwise over the inputs' (generic) type.
ValueBounds addBounds(const ValueBounds& a, const ValueBounds& b);
ValueBounds subtractBounds(const ValueBounds& a, const ValueBounds& b);
ValueBounds multiplyBounds(const ValueBounds& a, const ValueBounds& b);
ValueBounds divideBounds(const ValueBounds& a, const ValueBounds& b);
ValueBounds minBounds(const ValueBounds& a, const ValueBounds& b);
ValueBounds maxBounds(const ValueBounds& a, const ValueBounds& b);
ValueBounds mixBounds(const ValueBounds& a, const ValueBounds& b, const ValueBounds& t);
ValueBounds clampBounds(const ValueBounds& x, double min, double max);
ValueBounds absBounds(const ValueBounds& x);
ValueBounds powBounds(const ValueBounds& x, double exponent);
ValueBounds sinBounds(const ValueBounds& x);
ValueBounds remapBounds(const ValueBounds& x, double inMin, double inMax, double outMin, double outMax);

// Vectors.
ValueBounds splitComponentBounds(const ValueBounds& v, int component);
ValueBounds combineBounds(const ValueBounds& x, const ValueBounds& y, const ValueBounds& z);
ValueBounds transformBounds(const ValueBounds& p, const std::array<double, 3>& scale, const std::array<double, 3>& translate);

// image_height: the channel's range as ImageSampler reads it (null image: nothing known).
ValueBounds imageHeightBounds(const ValueBounds& uv, const std::array<double, 3>& tiling, int channel, const ImageBounds* image);

}  // namespace relevo
