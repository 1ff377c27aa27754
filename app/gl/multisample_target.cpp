#include "app/gl/multisample_target.h"

#include <algorithm>

namespace relevo::gl {

Result<MultisampleTarget> MultisampleTarget::create(int width, int height, int samples) {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples = std::min(samples, static_cast<int>(maxSamples));
    if (samples < 2) return Diagnostic::error(ErrorCode::Gpu, "the driver has no multisampling (GL_MAX_SAMPLES " + std::to_string(maxSamples) + ")");
    MultisampleTarget t;
    t.width_ = width;
    t.height_ = height;
    t.samples_ = samples;
    t.framebuffer_ = Framebuffer::create();
    t.color_ = Renderbuffer::create();
    t.depth_ = Renderbuffer::create();
    glNamedRenderbufferStorageMultisample(t.color_.id(), samples, GL_RGBA8, width, height);
    glNamedRenderbufferStorageMultisample(t.depth_.id(), samples, GL_DEPTH_COMPONENT24, width, height);
    glNamedFramebufferRenderbuffer(t.framebuffer_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color_.id());
    glNamedFramebufferRenderbuffer(t.framebuffer_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth_.id());
    if (glCheckNamedFramebufferStatus(t.framebuffer_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return Diagnostic::error(ErrorCode::Gpu, "multisampled framebuffer incomplete");
    return t;
}

void MultisampleTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

void MultisampleTarget::clear(const glm::vec4& color, float depth) const {
    glClearNamedFramebufferfv(framebuffer_.id(), GL_COLOR, 0, &color.x);
    glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &depth);
}

void MultisampleTarget::resolveInto(const RenderTarget& target) const {
    // Colour averaged over the samples; depth (GL_NEAREST is the only filter a depth blit takes) for
    // the difference view, which compares the two viewports' depths.
    glNamedFramebufferReadBuffer(framebuffer_.id(), GL_COLOR_ATTACHMENT0);
    glBlitNamedFramebuffer(framebuffer_.id(), target.framebuffer(), 0, 0, width_, height_, 0, 0, target.width(), target.height(),
                           GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
}

}  // namespace relevo::gl
