// Baked maps and image textures: the maps as pixels, texture uploads with their GL errors named, and
// the repair of non-finite bake texels.
#include <cmath>
#include <string>

#include "app/render/material_renderer.h"

namespace relevo {

ImagePixels BakedMaps::heightPixels() const {
    ImagePixels p{size, size, 1, std::vector<float>(static_cast<std::size_t>(size) * size)};
    const double range = hmax - hmin;
    for (std::size_t i = 0; i < p.data.size(); ++i)
        p.data[i] = range > 0 ? static_cast<float>((heightNormal[4 * i] - hmin) / range) : 0.0f;
    return p;
}

ImagePixels BakedMaps::normalPixels() const {
    ImagePixels p{size, size, 3, std::vector<float>(static_cast<std::size_t>(size) * size * 3)};
    for (std::size_t i = 0; i < static_cast<std::size_t>(size) * size; ++i)
        for (std::size_t c = 0; c < 3; ++c) p.data[3 * i + c] = std::clamp(heightNormal[4 * i + 1 + c] * 0.5f + 0.5f, 0.0f, 1.0f);
    return p;
}

gl::Texture uploadTexture(const ImagePixels& pixels, bool precise) {
    const int w = pixels.width, h = pixels.height, n = std::max(pixels.channels, 1);
    std::vector<float> rgba(static_cast<std::size_t>(w) * h * 4, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) {
                const std::size_t from = (static_cast<std::size_t>(y) * w + x) * n + std::min(c, n - 1);
                const std::size_t to = (static_cast<std::size_t>(h - 1 - y) * w + x) * 4 + c;
                rgba[to] = pixels.data.empty() ? 0.0f : pixels.data[from];
            }
    gl::Texture t = gl::Texture::create(GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), 1, precise ? GL_RGBA32F : GL_RGBA16, w, h);
    glTextureSubImage2D(t.id(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

namespace {

// Drains GL's error flags (a bounded number: a lost context reports GL_CONTEXT_LOST every time), so
// that the next glGetError is about the calls after this one.
void clearGlErrors() {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
}

std::string glErrorText(GLenum e) {
    switch (e) {
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        default: return "GL error " + std::to_string(e);
    }
}

}  // namespace

Result<gl::Texture> uploadImageTexture(const ImagePixels& pixels, const ImageTextureOptions& options) {
    static constexpr GLenum kInternal[4] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
    static constexpr GLenum kFormat[4] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    static constexpr GLint kChannel[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
    const int w = pixels.width, h = pixels.height, n = std::clamp(pixels.channels, 1, 4);
    const std::size_t rowFloats = static_cast<std::size_t>(w) * static_cast<std::size_t>(n);
    if (w <= 0 || h <= 0 || pixels.data.size() != rowFloats * static_cast<std::size_t>(h))
        return Diagnostic::error(ErrorCode::Image, "image of " + std::to_string(w) + "×" + std::to_string(h) + " has no pixels to upload");
    clearGlErrors();
    gl::Texture t = gl::Texture::create(GL_TEXTURE_2D);
    const int levels = options.mipmapped ? std::bit_width(static_cast<unsigned>(std::max(w, h))) : 1;
    glTextureStorage2D(t.id(), levels, kInternal[n - 1], w, h);
    // Row by row, flipped, straight from the decoded pixels: no second full-size copy in memory.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int y = 0; y < h; ++y)
        glTextureSubImage2D(t.id(), 0, 0, h - 1 - y, w, 1, kFormat[n - 1], GL_FLOAT, pixels.data.data() + rowFloats * static_cast<std::size_t>(y));
    const GLint swizzle[4] = {kChannel[0], kChannel[std::min(1, n - 1)], kChannel[std::min(2, n - 1)], kChannel[std::min(3, n - 1)]};
    glTextureParameteriv(t.id(), GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    if (options.mipmapped) glGenerateTextureMipmap(t.id());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, options.mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, options.clampRows ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        const ImageHeader size{{}, w, h, n};
        clearGlErrors();
        return Diagnostic::error(ErrorCode::Image, "the GPU refused a " + std::to_string(w) + "×" + std::to_string(h) + " texture of " +
                                                       std::to_string(n) + " float channels (" + std::to_string(size.decodedBytes() >> 20) +
                                                       " MiB): " + glErrorText(e));
    }
    return t;
}

// [SECTION] Non-finite bake texels
namespace {

// The range of the finite heights of RGBA texels (h in R); false when none is finite.
bool finiteHeightRange(const std::vector<float>& texels, double& lo, double& hi) {
    bool any = false;
    lo = hi = 0.0;
    for (std::size_t i = 0; i < texels.size(); i += 4) {
        const double h = texels[i];
        if (!std::isfinite(h)) continue;
        lo = any ? std::min(lo, h) : h;
        hi = any ? std::max(hi, h) : h;
        any = true;
    }
    return any;
}

// The uv of texel index (top row first) of a size² bake: its centre, as bake.frag evaluates it.
std::string texelUv(std::size_t texel, int size) {
    const std::size_t n = static_cast<std::size_t>(std::max(size, 1));
    const double u = (double(texel % n) + 0.5) / double(n), v = (double(n - 1 - texel / n) + 0.5) / double(n);
    char text[64];
    std::snprintf(text, sizeof text, "uv (%.9g, %.9g)", u, v);
    return text;
}

}  // namespace

bool repairNonFiniteTexels(BakedMaps& maps, Diagnostics& diagnostics) {
    std::vector<float>& texels = maps.heightNormal;
    const bool anyFinite = finiteHeightRange(texels, maps.hmin, maps.hmax);
    std::size_t nans = 0, infinities = 0, badNormals = 0, first = texels.size();
    for (std::size_t i = 0; i + 3 < texels.size(); i += 4) {
        float& h = texels[i];
        const bool badNormal = !std::isfinite(texels[i + 1]) || !std::isfinite(texels[i + 2]) || !std::isfinite(texels[i + 3]);
        if (std::isfinite(h) && !badNormal) continue;
        first = std::min(first, i / 4);
        if (std::isnan(h)) {
            ++nans;
            h = static_cast<float>(std::clamp(0.0, maps.hmin, maps.hmax));  // NaN has no side: 0, within the range
        } else if (!std::isfinite(h)) {
            ++infinities;
            h = static_cast<float>(h > 0 ? maps.hmax : maps.hmin);  // a peak beyond every finite texel: the range's end
        }
        if (badNormal) {
            ++badNormals;
            texels[i + 1] = 0.0f, texels[i + 2] = 0.0f, texels[i + 3] = 1.0f;  // flat, in tangent space
        }
    }
    if (first == texels.size()) return true;
    const std::string counts = std::to_string(nans) + " NaN and " + std::to_string(infinities) + " infinite heights and " +
                               std::to_string(badNormals) + " non-finite normals among " + std::to_string(texels.size() / 4) +
                               " texels, the first at " + texelUv(first, maps.size) +
                               "; a divide whose divisor reaches 0 is the usual cause";
    if (!anyFinite) {
        diagnostics.push_back(Diagnostic::error(ErrorCode::NonFinite, "the bake has no finite height: " + counts));
        return false;
    }
    diagnostics.push_back(Diagnostic::warning(ErrorCode::NonFinite, "the bake has " + counts +
                                                                        ". The height range is that of the finite heights: ±inf became its " +
                                                                        "ends, NaN 0 clamped into it, and those texels' normals flat"));
    return true;
}

}  // namespace relevo
