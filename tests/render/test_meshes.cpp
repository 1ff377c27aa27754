#include "tests/render/test_meshes.h"

#include <cmath>

namespace relevo::render_test {
namespace {

constexpr double kPi = 3.14159265358979323846;

void addQuads(TriangleMesh& mesh, int rows, int columns) {
    const auto at = [&](int r, int c) { return static_cast<std::uint32_t>(r * (columns + 1) + c); };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            // Counter-clockwise seen from outside (du × dv along the outward normal).
            mesh.indices.insert(mesh.indices.end(), {at(r, c), at(r + 1, c), at(r + 1, c + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(r, c), at(r + 1, c + 1), at(r, c + 1)});
        }
}

}  // namespace

TriangleMesh uvSphereMesh(int rings, int segments, bool tiltSeamDirections) {
    TriangleMesh mesh;
    mesh.source = "uv sphere";
    for (int r = 0; r <= rings; ++r)
        for (int c = 0; c <= segments; ++c) {
            const double u = double(r) / rings, v = double(c) / segments;
            // The seam's v = 1 column and the poles take the very positions of v = 0 and u = 0/1.
            const double s = kPi * u, t = c == segments ? 0.0 : 2.0 * kPi * v;
            const double ss = (r == 0 || r == rings) ? 0.0 : std::sin(s), cs = r == 0 ? 1.0 : r == rings ? -1.0 : std::cos(s);
            const glm::vec3 n(ss * std::cos(t), ss * std::sin(t), cs);
            mesh.positions.push_back(n);
            mesh.normals.push_back(n);
            mesh.uvs.emplace_back(u, v);
            // T along +u (the meridian, southwards); the bitangent cross(N, T) points along +v.
            mesh.tangents.emplace_back(std::cos(s) * std::cos(t), std::cos(s) * std::sin(t), -std::sin(s), 1.0f);
            glm::vec3 d = n;
            if (tiltSeamDirections && c == segments && r > 0 && r < rings) d = glm::normalize(n + glm::vec3(0.0f, 0.4f, 0.0f));
            mesh.displaceDirections.push_back(d);
        }
    addQuads(mesh, rings, segments);
    return mesh;
}

TriangleMesh facingHalf(const TriangleMesh& mesh, const glm::vec3& towardsEye) {
    const glm::vec3 towards = glm::normalize(towardsEye);
    TriangleMesh half = mesh;
    half.indices.clear();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::uint32_t* corner = &mesh.indices[3 * t];
        const glm::vec3 centre = mesh.positions[corner[0]] + mesh.positions[corner[1]] + mesh.positions[corner[2]];
        if (glm::dot(centre, towards) > -0.3f) half.indices.insert(half.indices.end(), corner, corner + 3);
    }
    return half;
}

TriangleMesh planeMesh(int n) {
    TriangleMesh mesh;
    mesh.source = "plane";
    for (int r = 0; r <= n; ++r)
        for (int c = 0; c <= n; ++c) {
            const float u = float(r) / float(n), v = float(c) / float(n);
            mesh.positions.emplace_back(2.0f * u - 1.0f, 2.0f * v - 1.0f, 0.0f);
            mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
            mesh.uvs.emplace_back(u, v);
            mesh.tangents.emplace_back(1.0f, 0.0f, 0.0f, 1.0f);
            mesh.displaceDirections.emplace_back(0.0f, 0.0f, 1.0f);
        }
    addQuads(mesh, n, n);
    return mesh;
}

}  // namespace relevo::render_test
