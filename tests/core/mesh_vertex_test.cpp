// The mesh vertex layout (core/mesh_vertex.h) is the one the mesh program declares, and mesh.bin holds
// the vertices and indices in it.
#include <gtest/gtest.h>

#include <cstring>
#include <regex>

#include "core/mesh_vertex.h"
#include "core/shader_library.h"

namespace relevo {
namespace {

TEST(MeshVertex, TheLayoutIsTheMeshProgramsAttributes) {
    const auto vert = shaderFile("programs/mesh.vert");
    ASSERT_TRUE(vert);
    const std::regex declaration(R"(layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*in\s+(\w+)\s+(\w+)\s*;)");
    std::size_t found = 0;
    for (auto it = std::sregex_iterator(vert->begin(), vert->end(), declaration); it != std::sregex_iterator(); ++it, ++found) {
        ASSERT_LT(found, std::size(kMeshAttributes)) << "mesh.vert declares more attributes than the layout: " << it->str();
        const MeshAttributeLayout& a = kMeshAttributes[found];
        EXPECT_EQ(std::stoul((*it)[1]), a.location) << it->str();
        EXPECT_EQ((*it)[2], a.glslType) << it->str();
        EXPECT_EQ((*it)[3], a.name) << it->str();
        EXPECT_EQ(a.components, (*it)[2] == "vec2" ? 2 : (*it)[2] == "vec3" ? 3 : 4) << it->str();
    }
    EXPECT_EQ(found, std::size(kMeshAttributes));
}

TEST(MeshVertex, TheBinaryIsTheVerticesThenTheIndices) {
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}};
    mesh.uvs = {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.25f}};
    mesh.tangents = {{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, -1}};
    mesh.displaceDirections = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0.6f, 0, 0.8f}};
    mesh.indices = {0, 1, 2, 1, 3, 2};
    const std::string bytes = meshBinary(mesh);
    ASSERT_EQ(bytes.size(), 4 * sizeof(PackedMeshVertex) + 6 * sizeof(std::uint32_t));
    auto floatAt = [&](std::size_t vertex, const char* name, int component) {
        for (const MeshAttributeLayout& a : kMeshAttributes)
            if (std::string(a.name) == name) {
                float f = 0;
                std::memcpy(&f, bytes.data() + vertex * sizeof(PackedMeshVertex) + a.offset + 4 * static_cast<std::size_t>(component), 4);
                return f;
            }
        ADD_FAILURE() << "no attribute " << name;
        return 0.0f;
    };
    EXPECT_EQ(floatAt(1, "a_position", 0), 1.0f);
    EXPECT_EQ(floatAt(3, "a_normal", 0), 1.0f);
    EXPECT_EQ(floatAt(3, "a_uv", 1), 0.25f);
    EXPECT_EQ(floatAt(3, "a_tangent", 3), -1.0f);
    EXPECT_EQ(floatAt(3, "a_displaceDirection", 2), 0.8f);
    std::uint32_t indices[6];
    std::memcpy(indices, bytes.data() + 4 * sizeof(PackedMeshVertex), sizeof indices);
    EXPECT_EQ(std::vector<std::uint32_t>(indices, indices + 6), mesh.indices);
}

}  // namespace
}  // namespace relevo
