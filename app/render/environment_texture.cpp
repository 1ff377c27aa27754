// Upload of an environment map with its mip chain.
#include "app/render/environment_texture.h"

#include <algorithm>
#include <bit>
#include <string>
#include <vector>

namespace relevo {

Result<gl::Texture> uploadEnvironmentTexture(const ImagePixels& rgb) {
    const int w = rgb.width, h = rgb.height;
    const std::size_t rowFloats = static_cast<std::size_t>(std::max(w, 0)) * 3;
    if (w <= 0 || h <= 0 || rgb.channels != 3 || rgb.data.size() != rowFloats * static_cast<std::size_t>(h))
        return Diagnostic::error(ErrorCode::Image, "environment map of " + std::to_string(w) + "×" + std::to_string(h) + " has no RGB pixels to upload");
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }  // earlier errors are not this upload's
    const int levels = std::bit_width(static_cast<unsigned>(std::max(w, h)));
    gl::Texture t = gl::Texture::create(GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), levels, GL_RGB32F, w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int y = 0; y < h; ++y)
        glTextureSubImage2D(t.id(), 0, 0, h - 1 - y, w, 1, GL_RGB, GL_FLOAT, rgb.data.data() + rowFloats * static_cast<std::size_t>(y));
    glGenerateTextureMipmap(t.id());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        return Diagnostic::error(ErrorCode::Image, "the GPU refused the " + std::to_string(w) + "×" + std::to_string(h) +
                                                       " environment map texture (GL error " + std::to_string(e) + ")");
    return t;
}

}  // namespace relevo
