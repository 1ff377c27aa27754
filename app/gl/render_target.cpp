// Offscreen framebuffer creation, clearing and top-row-first readback.
#include "app/gl/render_target.h"

#include <algorithm>
#include <cstring>

namespace relevo::gl {

namespace {

GLenum internalFormat(ColorFormat f) {
    switch (f) {
        case ColorFormat::RGBA8: return GL_RGBA8;
        case ColorFormat::RGBA32F: return GL_RGBA32F;
        case ColorFormat::R32F: return GL_R32F;
    }
    return GL_RGBA8;
}

GLenum pixelFormat(ColorFormat f) { return f == ColorFormat::R32F ? GL_RED : GL_RGBA; }

std::string statusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
        default: return "framebuffer status " + std::to_string(status);
    }
}

// Reverses row order in place: GL returns the bottom row first, images want the top row first.
template <class T>
void flipRows(std::vector<T>& pixels, std::size_t rowElements, std::size_t rows) {
    if (rows < 2) return;
    for (std::size_t top = 0, bottom = rows - 1; top < bottom; ++top, --bottom)
        std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(top * rowElements),
                         pixels.begin() + static_cast<std::ptrdiff_t>((top + 1) * rowElements),
                         pixels.begin() + static_cast<std::ptrdiff_t>(bottom * rowElements));
}

// Readback must not land in a bound pixel-pack buffer or pick up someone's row alignment.
void preparePack() {
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
}

}  // namespace

int channelCount(ColorFormat format) { return format == ColorFormat::R32F ? 1 : 4; }

Result<RenderTarget> RenderTarget::create(const RenderTargetDesc& desc) {
    auto fail = [](std::string message) { return Diagnostic::error(ErrorCode::Gpu, std::move(message)); };
    GLint maxSize = 0, maxAttachments = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxAttachments);
    if (desc.width <= 0 || desc.height <= 0 || desc.width > maxSize || desc.height > maxSize)
        return fail("render target size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                    " is outside 1.." + std::to_string(maxSize));
    if (desc.colors.empty() && desc.depth == DepthFormat::None) return fail("render target has no attachments");
    if (static_cast<GLint>(desc.colors.size()) > maxAttachments)
        return fail("render target asks for more colour attachments than GL_MAX_COLOR_ATTACHMENTS");

    RenderTarget target;
    target.desc_ = desc;
    target.framebuffer_ = Framebuffer::create();
    std::vector<GLenum> drawBuffers;
    for (std::size_t i = 0; i < desc.colors.size(); ++i) {
        Texture tex = Texture::create(GL_TEXTURE_2D);
        glTextureStorage2D(tex.id(), 1, internalFormat(desc.colors[i]), desc.width, desc.height);
        // Nearest and clamped so the result can be sampled texel-exact by a later pass.
        glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        const auto attachment = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i);
        glNamedFramebufferTexture(target.framebuffer_.id(), attachment, tex.id(), 0);
        drawBuffers.push_back(attachment);
        target.colors_.push_back(std::move(tex));
    }
    if (drawBuffers.empty()) {
        glNamedFramebufferDrawBuffer(target.framebuffer_.id(), GL_NONE);
        glNamedFramebufferReadBuffer(target.framebuffer_.id(), GL_NONE);
    } else {
        glNamedFramebufferDrawBuffers(target.framebuffer_.id(), static_cast<GLsizei>(drawBuffers.size()),
                                      drawBuffers.data());
    }
    if (desc.depth != DepthFormat::None) {
        target.depth_ = Texture::create(GL_TEXTURE_2D);
        const GLenum format = desc.depth == DepthFormat::Depth24 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT32F;
        glTextureStorage2D(target.depth_.id(), 1, format, desc.width, desc.height);
        glTextureParameteri(target.depth_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(target.depth_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glNamedFramebufferTexture(target.framebuffer_.id(), GL_DEPTH_ATTACHMENT, target.depth_.id(), 0);
    }
    const GLenum status = glCheckNamedFramebufferStatus(target.framebuffer_.id(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) return fail("render target incomplete: " + statusName(status));
    return target;
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, desc_.width, desc_.height);
}

void RenderTarget::clear(const glm::vec4& color, float depth) const {
    for (std::size_t i = 0; i < colors_.size(); ++i)
        glClearNamedFramebufferfv(framebuffer_.id(), GL_COLOR, static_cast<GLint>(i), &color.x);
    if (depth_) glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &depth);
}

std::vector<std::uint8_t> readTextureRGBA8(GLuint texture, int width, int height) {
    const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
    std::vector<std::uint8_t> pixels(w * h * 4);
    preparePack();
    // Reading the texture rather than the framebuffer needs no read-buffer or binding changes.
    glGetTextureImage(texture, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(pixels.size()), pixels.data());
    flipRows(pixels, w * 4, h);
    return pixels;
}

std::vector<std::uint8_t> RenderTarget::readPixelsRGBA8(std::size_t attachment) const {
    if (attachment >= colors_.size() || desc_.colors[attachment] != ColorFormat::RGBA8) return {};
    return readTextureRGBA8(colors_[attachment].id(), desc_.width, desc_.height);
}

std::vector<float> RenderTarget::readPixelsFloat(std::size_t attachment) const {
    if (attachment >= colors_.size() || desc_.colors[attachment] == ColorFormat::RGBA8) return {};
    const ColorFormat format = desc_.colors[attachment];
    const auto channels = static_cast<std::size_t>(channelCount(format));
    const auto w = static_cast<std::size_t>(desc_.width), h = static_cast<std::size_t>(desc_.height);
    std::vector<float> pixels(w * h * channels);
    preparePack();
    glGetTextureImage(colors_[attachment].id(), 0, pixelFormat(format), GL_FLOAT,
                      static_cast<GLsizei>(pixels.size() * sizeof(float)), pixels.data());
    flipRows(pixels, w * channels, h);
    return pixels;
}

}  // namespace relevo::gl
