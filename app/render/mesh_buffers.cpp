#include "app/render/mesh_buffers.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh_vertex.h"

namespace relevo {
namespace {

void attribute(GLuint vao, const MeshAttributeLayout& a) {
    glEnableVertexArrayAttrib(vao, a.location);
    glVertexArrayAttribFormat(vao, a.location, a.components, GL_FLOAT, GL_FALSE, static_cast<GLuint>(a.offset));
    glVertexArrayAttribBinding(vao, a.location, 0);
}

}  // namespace

Result<MeshBuffers> MeshBuffers::upload(const TriangleMesh& mesh) {
    const std::vector<PackedMeshVertex> packed = packMeshVertices(mesh);
    while (glGetError() != GL_NO_ERROR) {
    }
    MeshBuffers b;
    b.vao_ = gl::VertexArray::create();
    b.vertices_ = gl::Buffer::create();
    b.indices_ = gl::Buffer::create();
    glNamedBufferStorage(b.vertices_.id(), static_cast<GLsizeiptr>(packed.size() * sizeof(PackedMeshVertex)), packed.data(), 0);
    glNamedBufferStorage(b.indices_.id(), static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(), 0);
    if (glGetError() == GL_OUT_OF_MEMORY)
        return Diagnostic::error(ErrorCode::Gpu, "the GPU cannot hold the mesh '" + mesh.source + "' (" +
                                                     std::to_string(mesh.triangleCount()) + " triangles)");
    const GLuint vao = b.vao_.id();
    glVertexArrayVertexBuffer(vao, 0, b.vertices_.id(), 0, sizeof(PackedMeshVertex));
    glVertexArrayElementBuffer(vao, b.indices_.id());
    for (const MeshAttributeLayout& a : kMeshAttributes) attribute(vao, a);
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
