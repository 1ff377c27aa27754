// Move-only RAII owners for OpenGL object names, created with the GL 4.5 direct-state-access entry points.
#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace relevo::gl {

// A Traits type supplies static create(args...) -> GLuint and destroy(GLuint). Traits are used
// instead of function-pointer template arguments because epoxy's entry points are variables.
template <class Traits>
class Handle {
public:
    Handle() noexcept = default;
    // Takes ownership of an existing name (0 means empty).
    explicit Handle(GLuint adopted) noexcept : id_(adopted) {}
    ~Handle() { reset(); }

    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    // Needs a current context; arguments go to the glCreate* call (texture or query target, shader type).
    template <class... Args>
    [[nodiscard]] static Handle create(Args... args) {
        return Handle(Traits::create(args...));
    }

    [[nodiscard]] GLuint id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ != 0; }

    // Gives up ownership without deleting, e.g. to hand the name to another owner.
    [[nodiscard]] GLuint release() noexcept { return std::exchange(id_, 0); }

    void reset(GLuint adopted = 0) noexcept {
        if (id_ != 0) Traits::destroy(id_);
        id_ = adopted;
    }

private:
    GLuint id_ = 0;
};

namespace detail {

struct BufferTraits {
    static GLuint create() { GLuint n = 0; glCreateBuffers(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteBuffers(1, &n); }
};
struct VertexArrayTraits {
    static GLuint create() { GLuint n = 0; glCreateVertexArrays(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); }
};
struct TextureTraits {
    static GLuint create(GLenum target) { GLuint n = 0; glCreateTextures(target, 1, &n); return n; }
    static void destroy(GLuint n) { glDeleteTextures(1, &n); }
};
struct FramebufferTraits {
    static GLuint create() { GLuint n = 0; glCreateFramebuffers(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); }
};
struct RenderbufferTraits {
    static GLuint create() { GLuint n = 0; glCreateRenderbuffers(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteRenderbuffers(1, &n); }
};
struct ShaderTraits {
    static GLuint create(GLenum type) { return glCreateShader(type); }
    static void destroy(GLuint n) { glDeleteShader(n); }
};
struct ProgramTraits {
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint n) { glDeleteProgram(n); }
};
struct QueryTraits {
    static GLuint create(GLenum target) { GLuint n = 0; glCreateQueries(target, 1, &n); return n; }
    static void destroy(GLuint n) { glDeleteQueries(1, &n); }
};

}  // namespace detail

using Buffer = Handle<detail::BufferTraits>;
using VertexArray = Handle<detail::VertexArrayTraits>;
using Texture = Handle<detail::TextureTraits>;            // Texture::create(GL_TEXTURE_2D)
using Framebuffer = Handle<detail::FramebufferTraits>;
using Renderbuffer = Handle<detail::RenderbufferTraits>;
using Shader = Handle<detail::ShaderTraits>;              // Shader::create(GL_VERTEX_SHADER)
using Program = Handle<detail::ProgramTraits>;
using Query = Handle<detail::QueryTraits>;                // Query::create(GL_TIME_ELAPSED)

}  // namespace relevo::gl
