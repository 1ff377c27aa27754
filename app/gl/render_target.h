// An offscreen framebuffer (colour textures + depth) to render into and read back, top row first.
#pragma once

#include "app/gl/objects.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"

namespace relevo::gl {

enum class ColorFormat { RGBA8, RGBA32F, R32F };
enum class DepthFormat { None, Depth24, Depth32F };

int channelCount(ColorFormat format);

struct RenderTargetDesc {
    int width = 0;
    int height = 0;
    // Attachment 0 is the RGBA8 image; extra entries (e.g. an R32F height or RGBA32F data output)
    // become GL_COLOR_ATTACHMENT1... in order, all drawn to at once.
    std::vector<ColorFormat> colors{ColorFormat::RGBA8};
    DepthFormat depth = DepthFormat::Depth24;
};

// Reads an RGBA8 texture's level 0, top row first (width*height*4 bytes); works on any context that
// shares the texture, so a display thread can read what a render thread drew.
std::vector<std::uint8_t> readTextureRGBA8(GLuint texture, int width, int height);

class RenderTarget {
public:
    // Needs a current context. A Gpu error for bad sizes or an incomplete framebuffer.
    static Result<RenderTarget> create(const RenderTargetDesc& desc);

    RenderTarget(RenderTarget&&) noexcept = default;
    RenderTarget& operator=(RenderTarget&&) noexcept = default;

    int width() const { return desc_.width; }
    int height() const { return desc_.height; }
    const RenderTargetDesc& desc() const { return desc_; }
    GLuint framebuffer() const { return framebuffer_.id(); }
    std::size_t colorCount() const { return colors_.size(); }
    GLuint colorTexture(std::size_t attachment = 0) const { return colors_.at(attachment).id(); }
    // Depth is a texture (not a renderbuffer) so later passes may sample it.
    GLuint depthTexture() const { return depth_.id(); }

    // Binds as GL_FRAMEBUFFER and sets the viewport to the whole target.
    void bind() const;
    // Clears every colour attachment to color and depth to depth, without binding.
    void clear(const glm::vec4& color = glm::vec4(0.0f), float depth = 1.0f) const;

    // Row 0 is the top of the image (GL stores bottom-up); width*height*4 bytes. Empty if the
    // attachment is not RGBA8.
    std::vector<std::uint8_t> readPixelsRGBA8(std::size_t attachment = 0) const;
    // channelCount(format) floats per pixel, top row first. Float formats only; empty otherwise.
    std::vector<float> readPixelsFloat(std::size_t attachment = 0) const;

private:
    RenderTarget() = default;

    RenderTargetDesc desc_;
    Framebuffer framebuffer_;
    std::vector<Texture> colors_;
    Texture depth_;
};

}  // namespace relevo::gl
