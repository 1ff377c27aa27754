// The interleaved vertex a mesh is drawn from: one layout for the renderer's vertex buffer
// (app/render/mesh_buffers.cpp) and the export's mesh.bin (app/render/export_mesh.cpp), so the two
// cannot drift apart; the mesh program (programs/mesh.vert) declares the same locations.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace relevo {

struct PackedMeshVertex {
    glm::vec3 position, normal;
    glm::vec2 uv;
    glm::vec4 tangent;
    glm::vec3 displaceDirection;
};
static_assert(sizeof(PackedMeshVertex) == 15 * sizeof(float), "tightly packed floats");

// One attribute of PackedMeshVertex: its location in the mesh program, its GLSL name and type, its
// float count and byte offset, and what the host must put there.
struct MeshAttributeLayout {
    unsigned location;
    const char* name;
    const char* glslType;
    int components;
    std::size_t offset;
    const char* meaning;
};
inline constexpr MeshAttributeLayout kMeshAttributes[] = {
    {0, "a_position", "vec3", 3, offsetof(PackedMeshVertex, position), "object-space position"},
    {1, "a_normal", "vec3", 3, offsetof(PackedMeshVertex, normal), "unit shading normal"},
    {2, "a_uv", "vec2", 2, offsetof(PackedMeshVertex, uv), "texture coordinates, v up"},
    {3, "a_tangent", "vec4", 4, offsetof(PackedMeshVertex, tangent),
     "unit tangent along +u, w = ±1: bitangent = w · cross(normal, tangent.xyz) (glTF's convention)"},
    {4, "a_displaceDirection", "vec3", 3, offsetof(PackedMeshVertex, displaceDirection),
     "unit direction to displace along, the same for every vertex at one position (e.g. the normalised sum of the face "
     "normals there), so seams and hard edges do not crack"},
};

std::vector<PackedMeshVertex> packMeshVertices(const TriangleMesh& mesh);

// The mesh as one little-endian blob: the packed vertices, then the indices as uint32 (mesh.bin).
// indexOffset is where the indices start (vertexCount · sizeof(PackedMeshVertex)).
std::string meshBinary(const TriangleMesh& mesh);

}  // namespace relevo
