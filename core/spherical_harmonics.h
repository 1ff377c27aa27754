// Environment lighting's diffuse part: an equirectangular radiance map projected onto the nine real
// spherical harmonics of bands 0..2, and the irradiance they give (Ramamoorthi and Hanrahan's "An
// Efficient Representation for Irradiance Environment Maps", 2001). Nine coefficients per channel
// are all the irradiance of any map needs to within a few percent, cheap to compute once on the CPU
// and to evaluate per pixel (relevo_environmentDiffuse, shaders/lib/environment.glsl, sums the same).
//
// Directions are in world space, z up (the renderer's object space, core/surface.h). The map is
// equirectangular: column u in [0, 1) is the azimuth φ = 2π (u − ½) measured from +x towards +y, so
// the image's middle column looks along +x; the top row is the zenith (+z), the bottom row the nadir.
#pragma once
#include <array>

#include "core/image.h"

namespace relevo {

// The nine basis functions' coefficients per colour channel, in the order
// Y00, Y1−1, Y10, Y11, Y2−2, Y2−1, Y20, Y21, Y22 (index l·l + l + m).
using ShCoefficients = std::array<std::array<double, 3>, 9>;

// The nine real basis functions at a unit direction (the order above).
std::array<double, 9> shBasis(const std::array<double, 3>& direction);

// The unit direction of a point (u, v) of the map, v = 0 at the top row (the zenith).
std::array<double, 3> equirectDirection(double u, double v);

// The radiance map's projection: ∫ L(ω) Y_lm(ω) dω over the sphere, with each texel taken as
// constant over its own patch of the sphere (its solid angle and each basis function integrated in
// closed form over it, so a constant map projects exactly to its constant). Channels 0..2 of pixels
// (a grey image: channel 0 for all three); top row first.
ShCoefficients projectRadiance(const ImagePixels& pixels);

// Irradiance at a surface with this unit normal, E(n) = ∫ L(ω) max(n·ω, 0) dω, from the projection:
// Σ Â_l L_lm Y_lm(n) with Â_0 = π, Â_1 = 2π/3, Â_2 = π/4. A constant radiance L gives E = π L.
std::array<double, 3> irradiance(const ShCoefficients& radiance, const std::array<double, 3>& normal);

// What the shaders read: the coefficients of E/π (Â_l L_lm / π), the outgoing radiance of a white
// Lambertian surface, so that a constant environment L lights a base colour c as c · L.
ShCoefficients diffuseCoefficients(const ShCoefficients& radiance);

}  // namespace relevo
