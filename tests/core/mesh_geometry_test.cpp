// core/mesh_geometry: computed normals and tangents on shapes whose answer is known, shared
// displacement directions across split vertices, the unit-sphere fit and the mesh checks.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/limits.h"
#include "core/mesh_geometry.h"

namespace relevo {
namespace {

constexpr float kEps = 1e-5f;

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = kEps) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// A unit quad in the z = 0 plane facing +z, two triangles, uvs = (x, y) (or mirrored in u).
TriangleMesh quad(bool mirrorU = false) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (const glm::vec3& p : m.positions) m.uvs.push_back({mirrorU ? 1.0f - p.x : p.x, p.y});
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

// A cube of side 2 at the origin with 24 vertices: each face its own four (split normals and uvs).
TriangleMesh splitCube() {
    TriangleMesh m;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a)
        for (const float s : {1.0f, -1.0f}) {
            const glm::vec3 n = axes[a] * s, u = axes[(a + 1) % 3], v = glm::cross(n, u);
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            for (const glm::vec2& c : corners) {
                m.positions.push_back(n + u * c.x + v * c.y);
                m.uvs.push_back((c + 1.0f) * 0.5f);
            }
            for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
        }
    return m;
}

TEST(MeshGeometry, QuadNormalsAndUvAlignedTangents) {
    TriangleMesh m = quad();
    computeNormals(m, NormalSharing::PerVertex);
    computeTangents(m);
    ASSERT_EQ(m.tangents.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        expectNear(m.normals[i], {0, 0, 1});
        expectNear(glm::vec3(m.tangents[i]), {1, 0, 0});
        EXPECT_EQ(m.tangents[i].w, 1.0f);  // bitangent cross(+z, +x) = +y = +v
    }
}

TEST(MeshGeometry, MirroredUvFlipsHandedness) {
    TriangleMesh m = quad(true);
    computeNormals(m, NormalSharing::PerVertex);
    computeTangents(m);
    for (std::size_t i = 0; i < 4; ++i) {
        expectNear(glm::vec3(m.tangents[i]), {-1, 0, 0});  // u grows towards -x
        EXPECT_EQ(m.tangents[i].w, -1.0f);                 // cross(+z, -x) = -y, but v grows along +y
    }
}

TEST(MeshGeometry, DegenerateUvsGiveAnOrthogonalTangent) {
    TriangleMesh m = quad();
    for (glm::vec2& uv : m.uvs) uv = {0.5f, 0.5f};
    computeNormals(m, NormalSharing::PerVertex);
    computeTangents(m);
    for (const glm::vec4& t : m.tangents) {
        EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, kEps);
        EXPECT_NEAR(glm::dot(glm::vec3(t), glm::vec3(0, 0, 1)), 0.0f, kEps);
        EXPECT_EQ(t.w, 1.0f);
    }
    EXPECT_TRUE(checkMesh(m, false).ok());
}

TEST(MeshGeometry, CubeNormalsPerVertexAndPerPosition) {
    TriangleMesh m = splitCube();
    computeNormals(m, NormalSharing::PerVertex);
    for (std::size_t f = 0; f < 6; ++f)
        for (std::size_t c = 0; c < 4; ++c) {
            const glm::vec3 faceNormal = glm::cross(m.positions[f * 4 + 1] - m.positions[f * 4], m.positions[f * 4 + 2] - m.positions[f * 4]);
            expectNear(m.normals[f * 4 + c], glm::normalize(faceNormal));
        }
    // Shared over the corner: the three faces meet there at right angles, equal weights.
    computeNormals(m, NormalSharing::PerPosition);
    for (std::size_t i = 0; i < m.positions.size(); ++i) expectNear(m.normals[i], glm::normalize(m.positions[i]));
}

TEST(MeshGeometry, AngleWeightingIsIndependentOfTriangulation) {
    // One corner of the cube with its faces split into different numbers of triangles still points
    // along the diagonal: the weights are angles, not triangle counts.
    TriangleMesh m = splitCube();
    // Split the +x face (vertices 0..3) into four triangles around an added centre vertex.
    m.positions.push_back({1, 0, 0});
    m.uvs.push_back({0.5f, 0.5f});
    const std::uint32_t c = 24;
    m.indices.erase(m.indices.begin(), m.indices.begin() + 6);
    for (const std::uint32_t i : {0u, 1u, c, 1u, 2u, c, 2u, 3u, c, 3u, 0u, c}) m.indices.push_back(i);
    computeDisplaceDirections((computeNormals(m, NormalSharing::PerVertex), m));
    for (std::size_t i = 0; i < 24; ++i) expectNear(m.displaceDirections[i], glm::normalize(m.positions[i]));
}

TEST(MeshGeometry, DisplaceDirectionsAreSharedAcrossSeams) {
    TriangleMesh m = splitCube();
    computeNormals(m, NormalSharing::PerVertex);  // hard edges: three different normals per corner
    computeDisplaceDirections(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        for (std::size_t j = 0; j < m.positions.size(); ++j) {
            if (m.positions[i] == m.positions[j]) {
                EXPECT_EQ(m.displaceDirections[i], m.displaceDirections[j]);
            }
        }
    for (std::size_t i = 0; i < m.positions.size(); ++i) expectNear(m.displaceDirections[i], glm::normalize(m.positions[i]));
}

TEST(MeshGeometry, NegativeZeroSharesTheDirectionOfZero) {
    TriangleMesh m = quad();
    m.positions.push_back({-0.0f, 0.0f, 0.0f});  // a second copy of vertex 0, as a seam would split it
    m.uvs.push_back({0.25f, 0.0f});
    m.indices = {4, 1, 2, 0, 2, 3};
    computeNormals(m, NormalSharing::PerVertex);
    computeDisplaceDirections(m);
    EXPECT_EQ(m.displaceDirections[0], m.displaceDirections[4]);
}

TEST(MeshGeometry, FoldedSheetFallsBackToTheVertexNormal) {
    // The same quad twice, once facing each way: the face normals at every position cancel.
    TriangleMesh m = quad();
    m.indices = {0, 1, 2, 0, 2, 3, 0, 2, 1, 0, 3, 2};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    computeDisplaceDirections(m);
    for (const glm::vec3& d : m.displaceDirections) expectNear(d, {0, 0, 1});
}

TEST(MeshGeometry, CancellingFacesStillShareOneDirectionPerPosition) {
    // The folded sheet with split vertices of opposite normals at each corner (found by the fuzzer:
    // falling back to each vertex's own normal opened a crack).
    TriangleMesh m = quad();
    for (std::size_t i = 0; i < 4; ++i) {
        m.positions.push_back(m.positions[i]);
        m.uvs.push_back(m.uvs[i]);
    }
    m.indices = {0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6};
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, -1}, {0, 0, -1}, {0, 0, -1}, {1, 0, -1}};
    computeDisplaceDirections(m);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(m.displaceDirections[i], m.displaceDirections[i + 4]) << i;
    expectNear(m.displaceDirections[0], {0, 0, 1});  // the normals cancel too: vertex 0's
    expectNear(m.displaceDirections[3], glm::normalize(glm::vec3(1, 0, 0)));  // (0,0,1) + (1,0,-1)
}

TEST(MeshGeometry, DegenerateTrianglesGiveNoNaN) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 1}};  // a zero-area triangle; vertex 3 only in one
    m.uvs = {{0, 0}, {1, 0}, {2, 0}, {0, 1}};
    m.indices = {0, 1, 2, 3, 3, 3};
    computeNormals(m, NormalSharing::PerPosition);
    computeTangents(m);
    computeDisplaceDirections(m);
    EXPECT_TRUE(checkMesh(m).ok());
}

TEST(MeshGeometry, FitToUnitSphere) {
    TriangleMesh m = splitCube();
    for (glm::vec3& p : m.positions) p = p * 5.0f + glm::vec3(10, -2, 3);
    const Result<MeshFit> fit = fitToUnitSphere(m);
    ASSERT_TRUE(fit.ok());
    EXPECT_NEAR(fit->center.x, 10.0, 1e-9);
    EXPECT_NEAR(fit->center.y, -2.0, 1e-9);
    EXPECT_NEAR(fit->center.z, 3.0, 1e-9);
    EXPECT_NEAR(fit->radius, 5.0 * std::sqrt(3.0), 1e-6);
    EXPECT_NEAR(fit->scale, 1.0 / fit->radius, 1e-12);
    float farthest = 0.0f;
    for (const glm::vec3& p : m.positions) farthest = std::max(farthest, glm::length(p));
    EXPECT_NEAR(farthest, 1.0f, 1e-6f);
    expectNear(m.positions[0], glm::normalize(glm::vec3(1, -1, -1)), 1e-6f);
}

TEST(MeshGeometry, FitRefusesAPoint) {
    TriangleMesh m = quad();
    for (glm::vec3& p : m.positions) p = {3, 3, 3};
    m.source = "point.obj";
    const Result<MeshFit> fit = fitToUnitSphere(m);
    ASSERT_FALSE(fit.ok());
    EXPECT_EQ(fit.error().code, ErrorCode::Mesh);
    EXPECT_EQ(fit.error().file, "point.obj");
}

TEST(MeshGeometry, CheckMeshErrors) {
    const auto code = [](const TriangleMesh& m, bool complete = false) {
        const Status s = checkMesh(m, complete);
        return s.ok() ? std::string("ok") : std::string(errorCodeName(s.error().code)) + ": " + s.error().message;
    };
    TriangleMesh good = quad();
    good.source = "quad.obj";
    EXPECT_EQ(code(good), "ok");
    EXPECT_EQ(code(good, true).substr(0, 4), "Mesh");  // no normals yet

    TriangleMesh m = good;
    m.indices.push_back(0);
    EXPECT_EQ(code(m), "Mesh: 7 indices, not a multiple of 3 (three per triangle)");
    m = good;
    m.indices[4] = 4;
    EXPECT_EQ(code(m), "Mesh: triangle 1 uses vertex 4, but the mesh has 4 vertices");
    m = good;
    m.indices.clear();
    EXPECT_EQ(code(m), "Mesh: the mesh has no triangles");
    m = good;
    m.uvs.clear();
    EXPECT_EQ(code(m), "Mesh: 0 texture coordinates for 4 vertices");
    m = good;
    m.positions[2].y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(code(m).substr(0, 32), "Mesh: vertex 2: position (1, nan");
    m = good;
    m.uvs[3].x = std::numeric_limits<float>::infinity();
    EXPECT_EQ(code(m).substr(0, 35), "Mesh: vertex 3: texture coordinate ");
    m = good;
    m.indices.assign(3 * (limits::kMeshTriangles + 1), 0);
    EXPECT_EQ(code(m).substr(0, 5), "Limit");
    const Status s = checkMesh(m);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().file, "quad.obj");

    m = good;
    computeNormals(m, NormalSharing::PerVertex);
    computeTangents(m);
    computeDisplaceDirections(m);
    EXPECT_EQ(code(m, true), "ok");
    m.tangents[1].w = 0.5f;
    EXPECT_EQ(code(m, true).substr(0, 22), "Mesh: vertex 1: tangen");
    m.tangents[1].w = 1.0f;
    m.normals[0] *= 2.0f;
    EXPECT_EQ(code(m, true).substr(0, 21), "Mesh: vertex 0: norma");
}

TEST(MeshGeometry, GivenTangentsAndNormalsAreMadeUnit) {
    TriangleMesh m = quad();
    m.normals = {{0, 0, 2}, {0, 0, 0}, {0, 0, 1}, {0, 0, 0.5f}};  // a zero normal is replaced by the computed one
    normalizeNormals(m, NormalSharing::PerVertex);
    for (const glm::vec3& n : m.normals) expectNear(n, {0, 0, 1});
    m.tangents = {{2, 0, 1, 3}, {0, 0, 1, -0.2f}, {1, 1, 0, 1}, {0, 0, 0, 1}};
    orthonormalizeTangents(m);
    expectNear(glm::vec3(m.tangents[0]), {1, 0, 0});
    EXPECT_EQ(m.tangents[0].w, 1.0f);
    EXPECT_EQ(m.tangents[1].w, -1.0f);
    expectNear(glm::vec3(m.tangents[2]), glm::normalize(glm::vec3(1, 1, 0)));
    for (const glm::vec4& t : m.tangents) EXPECT_NEAR(glm::dot(glm::vec3(t), m.normals[0]), 0.0f, kEps);
}

}  // namespace
}  // namespace relevo
