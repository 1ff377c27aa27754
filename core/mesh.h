// A user's triangle mesh as Relevo displaces it: what the mesh loaders (app/mesh/) produce and the
// renderer draws as triangle patches. Pure data and the geometry that completes it (normals, tangents,
// the shared displacement direction); no file format, no GL.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"

namespace relevo {

// One vertex attribute per array, all of the same length (a vertex is an index into them).
struct TriangleMesh {
    std::vector<glm::vec3> positions;  // object space, after fitToUnitSphere
    std::vector<glm::vec3> normals;    // unit shading normals (the file's, or computed)
    std::vector<glm::vec2> uvs;        // texture coordinates as the file gives them (v up, OpenGL's convention)
    // xyz: unit tangent along +u orthogonal to the normal; w: ±1, the bitangent is w · cross(normal, xyz)
    // (glTF's and MikkTSpace's convention).
    std::vector<glm::vec4> tangents;
    // The unit direction the vertex is displaced along: the same for every vertex at one position, so
    // a seam (split uvs) or a hard edge (split normals) does not open a crack when displaced.
    std::vector<glm::vec3> displaceDirections;
    std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
    std::string source;                  // the file it came from, for messages

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Whether a path names a mesh file Relevo reads: .obj, .gltf or .glb (any case).
bool isMeshPath(std::string_view path);
// What a preset's "mesh" setting may hold: a mesh path of printable characters, at most
// limits::kStringBytes (it is shown and resolved, never reaches GLSL).
bool isMeshSettingValue(std::string_view path);

}  // namespace relevo
