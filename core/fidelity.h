// How true a rendered surface is: the CPU reference's normals (core/ray_cast.h) at chosen pixels of a
// view, normals read back from a GPU render of the same view, and the angular errors between them.
// One instance at the origin: object space is world space, so the view's matrix maps object space to
// clip space. Pass the inverse of (viewProjection · model) in double, e.g. for an OrbitCamera
// glm::inverse(glm::dmat4(camera.viewProjection(aspect))) — the float matrix the GPU used, inverted in double.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "core/ray_cast.h"

namespace relevo {

struct FidelitySample {
    int x = 0, y = 0;                         // pixel; y = 0 is the BOTTOM row (GL, glReadPixels order)
    std::array<double, 3> normal{0.0, 0.0, 0.0};  // unit, object space; zero where not hit
    bool hit = false;
    std::array<double, 3> position{0.0, 0.0, 0.0};  // the reference's object-space hit (castFidelitySamples only)
};

// Which pixels to sample, deterministically.
struct PixelSubset {
    int stride = 8;          // > 0: x = stride/2 + i·stride, y = stride/2 + j·stride (every stride-th pixel)
    int count = 0;           // used when stride ≤ 0: `count` distinct pixels drawn with `seed` (all when ≥ W·H)
    std::uint64_t seed = 1;  // splitmix64: the same pixels on every platform and standard library
};
// The pixels, ordered by row (y), then x.
std::vector<std::array<int, 2>> selectPixels(int width, int height, const PixelSubset& subset);

// The ray through the centre of pixel (x, y): NDC ((x + ½)/W·2 − 1, (y + ½)/H·2 − 1), from the near
// plane (NDC z = −1) to the far plane (z = 1): origin on the near plane, unit direction, tMax at the far plane.
Ray pixelRay(const glm::dmat4& inverseViewProjection, int width, int height, int x, int y);

// The reference's normal at each pixel (hit = false where the ray misses the surface). threads ≤ 0:
// one per hardware thread; the result does not depend on it.
std::vector<FidelitySample> castFidelitySamples(const DisplacedSurface& surface, const glm::dmat4& inverseViewProjection,
                                                int width, int height, std::span<const std::array<int, 2>> pixels,
                                                const RayCastOptions& options = {}, int threads = 1);

// A normal encoded as rgb = n·½ + ½ in 8 bits (RenderSettings::shading = Normals), decoded to unit length
// (the zero vector stays zero).
std::array<double, 3> decodeNormal(std::uint8_t r, std::uint8_t g, std::uint8_t b);

// An 8-bit image of a normals render, `channels` bytes per pixel (3 or 4), rows `width · channels` bytes apart.
struct NormalImage {
    std::span<const std::uint8_t> pixels;
    int width = 0, height = 0;
    int channels = 4;
    bool bottomRowFirst = true;  // glReadPixels order; false for top-down images (PNG files)
    // A pixel whose first min(channels, 4) bytes equal these is background (not hit). Clear to alpha 0:
    // the normals shader writes alpha 1, and every rgb is a valid normal's code.
    std::array<std::uint8_t, 4> background{0, 0, 0, 0};
};
// The rendered normals at the pixels (pixels outside the image: not hit).
std::vector<FidelitySample> readRenderedNormals(const NormalImage& image, std::span<const std::array<int, 2>> pixels);

// The angle between two directions in degrees (atan2(|a × b|, a · b): accurate for small angles too).
double angleDegrees(const std::array<double, 3>& a, const std::array<double, 3>& b);

struct NormalComparison {
    std::vector<double> errorsDegrees;  // per pixel hit in both, in the reference samples' order
    std::vector<std::array<int, 2>> pixels;  // the pixel of each error
    int bothHit = 0;
    int referenceOnly = 0;  // hit by the reference, background in the render
    int renderOnly = 0;     // drawn by the render, missed by the reference
    int unmatched = 0;      // reference samples whose pixel the render samples do not have
    double median = 0.0, p95 = 0.0, max = 0.0;  // of errorsDegrees (linear between order statistics); 0 when empty
};
// Pairs the samples by pixel (x, y).
NormalComparison compareNormals(std::span<const FidelitySample> reference, std::span<const FidelitySample> rendered);

}  // namespace relevo
