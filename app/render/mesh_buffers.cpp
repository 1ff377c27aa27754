#include "app/render/mesh_buffers.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace relevo {
namespace {

struct PackedVertex {
    glm::vec3 position, normal;
    glm::vec2 uv;
    glm::vec4 tangent;
    glm::vec3 displaceDirection;
};

void attribute(GLuint vao, MeshAttribute which, GLint components, std::size_t offset) {
    const GLuint index = static_cast<GLuint>(which);
    glEnableVertexArrayAttrib(vao, index);
    glVertexArrayAttribFormat(vao, index, components, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
    glVertexArrayAttribBinding(vao, index, 0);
}

}  // namespace

Result<MeshBuffers> MeshBuffers::upload(const TriangleMesh& mesh) {
    std::vector<PackedVertex> packed(mesh.vertexCount());
    for (std::size_t i = 0; i < packed.size(); ++i)
        packed[i] = {mesh.positions[i], mesh.normals[i], mesh.uvs[i], mesh.tangents[i], mesh.displaceDirections[i]};
    while (glGetError() != GL_NO_ERROR) {
    }
    MeshBuffers b;
    b.vao_ = gl::VertexArray::create();
    b.vertices_ = gl::Buffer::create();
    b.indices_ = gl::Buffer::create();
    glNamedBufferStorage(b.vertices_.id(), static_cast<GLsizeiptr>(packed.size() * sizeof(PackedVertex)), packed.data(), 0);
    glNamedBufferStorage(b.indices_.id(), static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(), 0);
    if (glGetError() == GL_OUT_OF_MEMORY)
        return Diagnostic::error(ErrorCode::Gpu, "the GPU cannot hold the mesh '" + mesh.source + "' (" +
                                                     std::to_string(mesh.triangleCount()) + " triangles)");
    const GLuint vao = b.vao_.id();
    glVertexArrayVertexBuffer(vao, 0, b.vertices_.id(), 0, sizeof(PackedVertex));
    glVertexArrayElementBuffer(vao, b.indices_.id());
    attribute(vao, MeshAttribute::Position, 3, offsetof(PackedVertex, position));
    attribute(vao, MeshAttribute::Normal, 3, offsetof(PackedVertex, normal));
    attribute(vao, MeshAttribute::Uv, 2, offsetof(PackedVertex, uv));
    attribute(vao, MeshAttribute::Tangent, 4, offsetof(PackedVertex, tangent));
    attribute(vao, MeshAttribute::DisplaceDirection, 3, offsetof(PackedVertex, displaceDirection));
    b.indexCount_ = static_cast<GLsizei>(mesh.indices.size());
    return b;
}

void MeshBuffers::drawPatches(int trianglesPerDraw) const {
    glBindVertexArray(vao_.id());
    glPatchParameteri(GL_PATCH_VERTICES, 3);
    const GLsizei step = trianglesPerDraw > 0 ? 3 * trianglesPerDraw : indexCount_;
    for (GLsizei first = 0; first < indexCount_; first += step)
        glDrawElements(GL_PATCHES, std::min(step, indexCount_ - first), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t)));
}

}  // namespace relevo
