#include "core/mesh_vertex.h"

#include <bit>
#include <cstring>

namespace relevo {

std::vector<PackedMeshVertex> packMeshVertices(const TriangleMesh& mesh) {
    std::vector<PackedMeshVertex> packed(mesh.vertexCount());
    for (std::size_t i = 0; i < packed.size(); ++i)
        packed[i] = {mesh.positions[i], mesh.normals[i], mesh.uvs[i], mesh.tangents[i], mesh.displaceDirections[i]};
    return packed;
}

std::string meshBinary(const TriangleMesh& mesh) {
    static_assert(std::endian::native == std::endian::little, "mesh.bin is little-endian, as every GPU host reads it");
    const std::vector<PackedMeshVertex> vertices = packMeshVertices(mesh);
    const std::size_t vertexBytes = vertices.size() * sizeof(PackedMeshVertex);
    std::string bytes(vertexBytes + mesh.indices.size() * sizeof(std::uint32_t), '\0');
    if (vertexBytes) std::memcpy(bytes.data(), vertices.data(), vertexBytes);
    if (!mesh.indices.empty()) std::memcpy(bytes.data() + vertexBytes, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
    return bytes;
}

}  // namespace relevo
