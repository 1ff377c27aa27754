// Buffer textures for the graph interpreter: new storage per upload (a structural edit), so a draw
// still in flight keeps reading the old contents.
#include "app/render/interpreter_buffers.h"

#include <algorithm>

namespace relevo {
namespace {

template <class T>
void store(gl::Buffer& buffer, gl::Texture& texture, const std::vector<T>& data, GLenum format) {
    buffer = gl::Buffer::create();
    std::vector<T> texels = data;
    texels.resize(std::max<std::size_t>(texels.size(), 4), T{});  // at least one texel
    glNamedBufferStorage(buffer.id(), static_cast<GLsizeiptr>(texels.size() * sizeof(T)), texels.data(), 0);
    texture = gl::Texture::create(GL_TEXTURE_BUFFER);
    glTextureBuffer(texture.id(), format, buffer.id());
}

}  // namespace

void InterpreterBuffers::upload(const GraphProgram& program) {
    store(codeBuffer_, code_, program.code, GL_RGBA32I);
    store(paramsBuffer_, params_, program.params, GL_RGBA32F);
}

void InterpreterBuffers::bind() const {
    glBindTextureUnit(kInterpreterCodeUnit, code_.id());
    glBindTextureUnit(kInterpreterParamsUnit, params_.id());
}

}  // namespace relevo
