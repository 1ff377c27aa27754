// An equirectangular HDR/EXR environment that lights the preview (shaders/lib/lighting.glsl): its
// pixels, reduced to what the GPU needs, and their spherical-harmonic projection for the diffuse part
// (core/spherical_harmonics.h). Decoding is the ImageLoader's (OpenImageIO in app/); this file checks
// the budget and prepares what the renderer uploads (uploadImageTexture, app/render/material_renderer.h).
#pragma once
#include <memory>
#include <string>

#include "core/image.h"
#include "core/render_settings.h"
#include "core/spherical_harmonics.h"

namespace relevo {

struct EnvironmentMap {
    std::string path;    // the file, as given
    ImagePixels pixels;  // RGB, top row first, every value finite and ≥ 0, at most kEnvironmentTextureWidth wide
    ShCoefficients radiance{};  // projectRadiance(pixels)
};

// Reads an environment map: the header checked against limits::kEnvironmentDecodedBytes before any
// decode, then decoded by images, negative values (an EXR may hold them) made 0, halved until it
// fits limits::kEnvironmentTextureWidth, projected. An Image error naming the file when it is
// missing, not an image the loader reads, corrupt, too large, or smaller than 2 × 1 texels.
Result<std::shared_ptr<const EnvironmentMap>> loadEnvironmentMap(ImageLoader& images, const std::string& path);

// The map's pixels halved by a 2 × 2 box (odd sides keep their last row or column's weight right:
// each output texel averages the input texels it covers).
ImagePixels halveImage(const ImagePixels& pixels);

// What the surface programs' environment uniforms get for this map at this strength.
EnvironmentLighting environmentLighting(const EnvironmentMap& map, double strength);

}  // namespace relevo
