// A multisampled colour + depth framebuffer that resolves into a RenderTarget of the same size: the
// preview draws into it for anti-aliased edges, and everything after (display, difference view,
// readback) reads the resolved RenderTarget as before.
#pragma once
#include "app/gl/objects.h"
#include "app/gl/render_target.h"
#include "core/result.h"

namespace relevo::gl {

class MultisampleTarget {
public:
    // RGBA8 and 24-bit depth renderbuffers of samples (clamped to GL_MAX_SAMPLES) samples. A Gpu error
    // when the driver has no multisampling or the framebuffer is incomplete: draw single-sampled then.
    static Result<MultisampleTarget> create(int width, int height, int samples);

    int samples() const { return samples_; }
    // Binds as GL_FRAMEBUFFER with the viewport over the whole target.
    void bind() const;
    void clear(const glm::vec4& color, float depth = 1.0f) const;
    // Resolves colour and depth into target (the same size; colour attachment 0 and its depth).
    void resolveInto(const RenderTarget& target) const;

private:
    MultisampleTarget() = default;
    int width_ = 0, height_ = 0, samples_ = 0;
    Framebuffer framebuffer_;
    Renderbuffer color_, depth_;
};

}  // namespace relevo::gl
