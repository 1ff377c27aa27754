// The environment map's GL texture (shaders/lib/environment.glsl's u_environmentMap, unit
// kEnvironmentMapUnit of core/render_settings.h): RGB float, rows flipped so texture v = 1 is the
// map's top row (the zenith), a full mip chain for the specular lobe's blur.
#pragma once
#include "app/gl/objects.h"
#include "core/image.h"

namespace relevo {

// Linear-mipmap-linear filtering, repeat across the azimuth (u), clamped at the poles (v). An Image
// error when there are no pixels or the driver refuses the texture (GL_OUT_OF_MEMORY).
Result<gl::Texture> uploadEnvironmentTexture(const ImagePixels& rgb);

}  // namespace relevo
