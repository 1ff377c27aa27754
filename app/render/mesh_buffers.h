// A triangle mesh (core/mesh.h) on the GPU: one interleaved vertex buffer (core/mesh_vertex.h) and an
// index buffer in a vertex array whose attribute locations are the mesh program's (programs/mesh.vert).
#pragma once
#include "app/gl/objects.h"
#include "core/mesh.h"

namespace relevo {

class MeshBuffers {
public:
    // Needs a current context. A Gpu error when the driver cannot hold the buffers (GL_OUT_OF_MEMORY).
    static Result<MeshBuffers> upload(const TriangleMesh& mesh);

    // Draws every triangle as a 3-vertex patch with the bound program, at most trianglesPerDraw in
    // one draw call (0: all in one).
    void drawPatches(int trianglesPerDraw) const;
    std::size_t triangleCount() const { return static_cast<std::size_t>(indexCount_ / 3); }

private:
    gl::VertexArray vao_;
    gl::Buffer vertices_, indices_;
    GLsizei indexCount_ = 0;
};

}  // namespace relevo
