// Normals, tangents, displacement directions, the unit-sphere fit and the checks (core/mesh_geometry.h).
// Sums are in double: a vertex of a dense mesh gathers many small contributions.
#include "core/mesh_geometry.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "core/limits.h"

namespace relevo {
namespace {

glm::dvec3 toD(const glm::vec3& v) { return glm::dvec3(v); }

// The angle between a and b, robust for tiny and zero vectors (0 when either is zero).
double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// A unit vector orthogonal to unit n: the cross product with the axis least aligned with it.
glm::dvec3 anyOrthogonal(const glm::dvec3& n) {
    const glm::dvec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z) ? glm::dvec3(1, 0, 0)
                         : std::abs(n.y) <= std::abs(n.z)                                 ? glm::dvec3(0, 1, 0)
                                                                                          : glm::dvec3(0, 0, 1);
    return glm::normalize(glm::cross(n, a));
}

// v normalised, or nothing when its length is zero or not finite.
bool normalized(const glm::dvec3& v, glm::dvec3& out) {
    const double len = glm::length(v);
    if (!(len > 0.0) || !std::isfinite(len)) return false;
    out = v / len;
    return std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
}

// The bit pattern of a position, +0 and -0 alike, as a key.
struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (const std::uint32_t w : {k.x, k.y, k.z}) h = (h ^ w) * 1099511628211ull;
        return static_cast<std::size_t>(h);
    }
};
std::uint32_t bitsOf(float f) { return std::bit_cast<std::uint32_t>(f == 0.0f ? 0.0f : f); }

// For every vertex, the number of its distinct position (0, 1, … in order of first appearance).
std::vector<std::uint32_t> positionIds(const TriangleMesh& mesh, std::size_t& distinct) {
    std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> ids;
    ids.reserve(mesh.positions.size());
    std::vector<std::uint32_t> out(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        const auto [it, inserted] = ids.try_emplace(PositionKey{bitsOf(p.x), bitsOf(p.y), bitsOf(p.z)},
                                                    static_cast<std::uint32_t>(ids.size()));
        out[i] = it->second;
    }
    distinct = ids.size();
    return out;
}

// Calls f(corner vertex, unit face normal, corner angle) for the three corners of every triangle
// with a non-zero area.
template <class F>
void forEachCorner(const TriangleMesh& mesh, F&& f) {
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const glm::dvec3 p[3] = {toD(mesh.positions[v[0]]), toD(mesh.positions[v[1]]), toD(mesh.positions[v[2]])};
        glm::dvec3 n;
        if (!normalized(glm::cross(p[1] - p[0], p[2] - p[0]), n)) continue;
        for (int c = 0; c < 3; ++c) f(v[c], n, angleBetween(p[(c + 1) % 3] - p[c], p[(c + 2) % 3] - p[c]));
    }
}

// The angle-weighted sums of face normals, one per group (a vertex, or a distinct position).
std::vector<glm::dvec3> weightedNormalSums(const TriangleMesh& mesh, const std::vector<std::uint32_t>& group, std::size_t groups) {
    std::vector<glm::dvec3> sums(groups, glm::dvec3(0.0));
    forEachCorner(mesh, [&](std::uint32_t v, const glm::dvec3& n, double angle) { sums[group[v]] += n * angle; });
    return sums;
}

std::vector<std::uint32_t> identityGroups(std::size_t n) {
    std::vector<std::uint32_t> g(n);
    for (std::size_t i = 0; i < n; ++i) g[i] = static_cast<std::uint32_t>(i);
    return g;
}

// The computed normal of every vertex, shared as `sharing` says.
std::vector<glm::vec3> computedNormals(const TriangleMesh& mesh, NormalSharing sharing) {
    std::size_t groups = mesh.positions.size();
    const std::vector<std::uint32_t> group =
        sharing == NormalSharing::PerPosition ? positionIds(mesh, groups) : identityGroups(mesh.positions.size());
    const std::vector<glm::dvec3> sums = weightedNormalSums(mesh, group, groups);
    std::vector<glm::vec3> out(mesh.positions.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        glm::dvec3 n;
        if (!normalized(sums[group[i]], n) && !normalized(toD(mesh.positions[i]), n)) n = glm::dvec3(0, 0, 1);
        out[i] = glm::vec3(n);
    }
    return out;
}

std::string vertexText(std::size_t i) { return "vertex " + std::to_string(i); }

bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

template <class V>
std::string describe(const V& v) {
    std::string s = "(";
    for (int i = 0; i < V::length(); ++i) s += (i ? ", " : "") + formatNumber(static_cast<double>(v[i]));
    return s + ")";
}

}  // namespace

void computeNormals(TriangleMesh& mesh, NormalSharing sharing) { mesh.normals = computedNormals(mesh, sharing); }

void normalizeNormals(TriangleMesh& mesh, NormalSharing sharing) {
    std::vector<glm::vec3> computed;  // only when some normal is zero
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
        glm::dvec3 n;
        if (normalized(toD(mesh.normals[i]), n)) {
            mesh.normals[i] = glm::vec3(n);
            continue;
        }
        if (computed.empty()) computed = computedNormals(mesh, sharing);
        mesh.normals[i] = computed[i];
    }
}

void computeTangents(TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    std::vector<glm::dvec3> tangentSums(n, glm::dvec3(0.0)), bitangentSums(n, glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const glm::dvec3 p[3] = {toD(mesh.positions[v[0]]), toD(mesh.positions[v[1]]), toD(mesh.positions[v[2]])};
        const glm::dvec2 uv[3] = {glm::dvec2(mesh.uvs[v[0]]), glm::dvec2(mesh.uvs[v[1]]), glm::dvec2(mesh.uvs[v[2]])};
        const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
        const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
        const double det = d1.x * d2.y - d2.x * d1.y;  // twice the signed uv area
        if (!(std::abs(det) > 0.0) || !std::isfinite(1.0 / det)) continue;  // degenerate uvs: MikkTSpace skips these too
        // The position's gradient along u and along v over the triangle.
        const glm::dvec3 faceT = (e1 * d2.y - e2 * d1.y) / det;
        const glm::dvec3 faceB = (e2 * d1.x - e1 * d2.x) / det;
        for (int c = 0; c < 3; ++c) {
            const glm::dvec3 nrm = toD(mesh.normals[v[c]]);
            const double angle = angleBetween(p[(c + 1) % 3] - p[c], p[(c + 2) % 3] - p[c]);
            glm::dvec3 tc, bc;
            // Per corner, projected into the vertex's tangent plane and normalised (MikkTSpace's vOs, vOt).
            if (normalized(faceT - nrm * glm::dot(nrm, faceT), tc)) tangentSums[v[c]] += tc * angle;
            if (normalized(faceB - nrm * glm::dot(nrm, faceB), bc)) bitangentSums[v[c]] += bc * angle;
        }
    }
    mesh.tangents.assign(n, glm::vec4(0.0f));
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 nrm = toD(mesh.normals[i]);
        glm::dvec3 tangent;
        if (!normalized(tangentSums[i] - nrm * glm::dot(nrm, tangentSums[i]), tangent)) tangent = anyOrthogonal(nrm);
        const double w = glm::dot(glm::cross(nrm, tangent), bitangentSums[i]) < 0.0 ? -1.0 : 1.0;
        mesh.tangents[i] = glm::vec4(glm::vec3(tangent), static_cast<float>(w));
    }
}

void orthonormalizeTangents(TriangleMesh& mesh) {
    for (std::size_t i = 0; i < mesh.tangents.size(); ++i) {
        const glm::dvec3 nrm = toD(mesh.normals[i]);
        const glm::dvec3 t = toD(glm::vec3(mesh.tangents[i]));
        glm::dvec3 tangent;
        if (!normalized(t - nrm * glm::dot(nrm, t), tangent)) tangent = anyOrthogonal(nrm);
        mesh.tangents[i] = glm::vec4(glm::vec3(tangent), mesh.tangents[i].w < 0.0f ? -1.0f : 1.0f);
    }
}

void computeDisplaceDirections(TriangleMesh& mesh) {
    std::size_t groups = 0;
    const std::vector<std::uint32_t> group = positionIds(mesh, groups);
    const std::vector<glm::dvec3> sums = weightedNormalSums(mesh, group, groups);
    // A sum this much shorter than the angles that made it is cancellation, not a direction.
    std::vector<double> angleSums(groups, 0.0);
    forEachCorner(mesh, [&](std::uint32_t v, const glm::dvec3&, double angle) { angleSums[group[v]] += angle; });
    // Where the face normals cancel, the vertex normals at the position stand in, summed, and where
    // those cancel too the first vertex's: always one direction per position, so nothing cracks.
    std::vector<glm::dvec3> normalSums(groups, glm::dvec3(0.0));
    std::vector<std::size_t> firstVertex(groups, mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        normalSums[group[i]] += toD(mesh.normals[i]);
        firstVertex[group[i]] = std::min(firstVertex[group[i]], i);
    }
    std::vector<glm::vec3> direction(groups);
    for (std::size_t g = 0; g < groups; ++g) {
        glm::dvec3 d;
        if (glm::length(sums[g]) > 1e-6 * angleSums[g] && normalized(sums[g], d)) direction[g] = glm::vec3(d);
        else if (normalized(normalSums[g], d)) direction[g] = glm::vec3(d);
        else direction[g] = mesh.normals[firstVertex[g]];
    }
    mesh.displaceDirections.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) mesh.displaceDirections[i] = direction[group[i]];
}

Result<MeshFit> fitToUnitSphere(TriangleMesh& mesh) {
    if (mesh.positions.empty()) return Diagnostic::error(ErrorCode::Mesh, "the mesh has no vertices").inFile(mesh.source);
    glm::dvec3 lo(toD(mesh.positions[0])), hi(lo);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, toD(p));
        hi = glm::max(hi, toD(p));
    }
    MeshFit fit;
    fit.center = (lo + hi) * 0.5;
    for (const glm::vec3& p : mesh.positions) fit.radius = std::max(fit.radius, glm::length(toD(p) - fit.center));
    if (!(fit.radius > 0.0) || !std::isfinite(1.0 / fit.radius))
        return Diagnostic::error(ErrorCode::Mesh, "every vertex is at the same point; the mesh has no size").inFile(mesh.source);
    fit.scale = 1.0 / fit.radius;
    for (glm::vec3& p : mesh.positions) p = glm::vec3((toD(p) - fit.center) * fit.scale);
    return fit;
}

Status checkMesh(const TriangleMesh& mesh, bool complete) {
    const auto fail = [&](ErrorCode code, std::string message) -> Status {
        return Diagnostic::error(code, std::move(message)).inFile(mesh.source);
    };
    const std::size_t n = mesh.positions.size();
    if (n > limits::kMeshVertices)
        return fail(ErrorCode::Limit, std::to_string(n) + " vertices, more than the limit of " + std::to_string(limits::kMeshVertices));
    if (mesh.indices.size() % 3 != 0)
        return fail(ErrorCode::Mesh, std::to_string(mesh.indices.size()) + " indices, not a multiple of 3 (three per triangle)");
    if (mesh.indices.empty()) return fail(ErrorCode::Mesh, "the mesh has no triangles");
    if (mesh.triangleCount() > limits::kMeshTriangles)
        return fail(ErrorCode::Limit, std::to_string(mesh.triangleCount()) + " triangles, more than the limit of " +
                                          std::to_string(limits::kMeshTriangles));
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            return fail(ErrorCode::Mesh, "triangle " + std::to_string(i / 3) + " uses vertex " + std::to_string(mesh.indices[i]) +
                                             ", but the mesh has " + std::to_string(n) + " vertices");
    const auto sized = [&](std::size_t size, const char* what, bool required) -> Status {
        if (size == n || (size == 0 && !required)) return {};
        return fail(ErrorCode::Mesh, std::to_string(size) + " " + what + " for " + std::to_string(n) + " vertices");
    };
    if (Status s = sized(mesh.uvs.size(), "texture coordinates", true); !s) return s;
    if (Status s = sized(mesh.normals.size(), "normals", complete); !s) return s;
    if (Status s = sized(mesh.tangents.size(), "tangents", complete); !s) return s;
    if (Status s = sized(mesh.displaceDirections.size(), "displacement directions", complete); !s) return s;
    const auto unit = [](const glm::vec3& v) { return std::abs(glm::length(v) - 1.0f) <= 1e-3f; };
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite(mesh.positions[i])) return fail(ErrorCode::Mesh, vertexText(i) + ": position " + describe(mesh.positions[i]) + " is not finite");
        if (!finite(mesh.uvs[i])) return fail(ErrorCode::Mesh, vertexText(i) + ": texture coordinate " + describe(mesh.uvs[i]) + " is not finite");
        if (i < mesh.normals.size() && !finite(mesh.normals[i]))
            return fail(ErrorCode::Mesh, vertexText(i) + ": normal " + describe(mesh.normals[i]) + " is not finite");
        if (i < mesh.tangents.size() && !finite(mesh.tangents[i]))
            return fail(ErrorCode::Mesh, vertexText(i) + ": tangent " + describe(mesh.tangents[i]) + " is not finite");
        if (i < mesh.displaceDirections.size() && !finite(mesh.displaceDirections[i]))
            return fail(ErrorCode::Mesh, vertexText(i) + ": displacement direction is not finite");
        if (!complete) continue;
        if (!unit(mesh.normals[i])) return fail(ErrorCode::Mesh, vertexText(i) + ": normal " + describe(mesh.normals[i]) + " is not of unit length");
        if (!unit(glm::vec3(mesh.tangents[i])) || std::abs(mesh.tangents[i].w) != 1.0f)
            return fail(ErrorCode::Mesh, vertexText(i) + ": tangent " + describe(mesh.tangents[i]) + " is not a unit vector with w = ±1");
        if (!unit(mesh.displaceDirections[i]))
            return fail(ErrorCode::Mesh, vertexText(i) + ": displacement direction is not of unit length");
    }
    return {};
}

}  // namespace relevo
