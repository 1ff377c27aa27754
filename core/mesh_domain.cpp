#include "core/mesh_domain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace relevo {
namespace {

// The largest eigenvalue of the symmetric 2×2 matrix [a b; b c].
double largestEigenvalue(double a, double b, double c) {
    const double mean = 0.5 * (a + c), spread = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    return mean + spread;
}

// |d uv / d s| over one triangle. With p = p0 + s e1 + t e2 and uv = uv0 + A (s, t), a move dp in
// the triangle's plane changes uv by A (EᵀE)⁻¹ Eᵀ dp, whose largest gain is √λmax(A (EᵀE)⁻¹ Aᵀ).
// A triangle of no area draws no pixel: 0.
double triangleUvRate(const glm::dvec3& e1, const glm::dvec3& e2, const glm::dvec2& d1, const glm::dvec2& d2) {
    const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 1e-24 * g11 * g22)) return 0.0;
    // (EᵀE)⁻¹ = [g22 −g12; −g12 g11] / det; A = [d1 d2] (columns).
    const double i11 = g22 / det, i12 = -g12 / det, i22 = g11 / det;
    auto entry = [&](int r, int c) {  // (A G⁻¹ Aᵀ)[r][c]
        const double ar0 = d1[r], ar1 = d2[r], ac0 = d1[c], ac1 = d2[c];
        return ar0 * (i11 * ac0 + i12 * ac1) + ar1 * (i12 * ac0 + i22 * ac1);
    };
    return std::sqrt(std::max(0.0, largestEigenvalue(entry(0, 0), entry(0, 1), entry(1, 1))));
}

// |d D / d s| over one triangle for D = normalize(Σ wᵢ dᵢ): the unnormalised mix changes by at most
// Σ |dᵢ − d₀| |∇wᵢ| (|∇wᵢ| = 1 / the altitude from corner i), and normalising a vector of length at
// least √min(dᵢ·dⱼ) (Σ wᵢwⱼ dᵢ·dⱼ with Σ wᵢwⱼ = 1) multiplies the change by at most its inverse.
double triangleDirectionRate(const glm::dvec3 p[3], const glm::dvec3 d[3]) {
    const double minDot = std::min({glm::dot(d[0], d[1]), glm::dot(d[1], d[2]), glm::dot(d[0], d[2]), 1.0});
    if (minDot <= 0.01) return std::numeric_limits<double>::infinity();
    const double twiceArea = glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    if (!(twiceArea > 0.0)) return 0.0;
    double change = 0.0;
    for (int i = 1; i < 3; ++i) {
        const double opposite = glm::length(p[(i + 1) % 3] - p[(i + 2) % 3]);  // altitude_i = twiceArea / opposite
        change += glm::length(d[i] - d[0]) * opposite / twiceArea;
    }
    return change / std::sqrt(minDot);
}

}  // namespace

BoundsDomain meshDomain(const TriangleMesh& mesh) {
    BoundsDomain domain;
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::array<double, 3> lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    std::array<double, 2> uvLo{inf, inf}, uvHi{-inf, -inf};
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], double(mesh.positions[v][c]));
            hi[c] = std::max(hi[c], double(mesh.positions[v][c]));
            if (c < 2) {
                uvLo[c] = std::min(uvLo[c], double(mesh.uvs[v][c]));
                uvHi[c] = std::max(uvHi[c], double(mesh.uvs[v][c]));
            }
        }
    // The GPU interpolates in float: a barycentric mix may round just past the corners' box.
    auto widened = [](double a, double b) {
        const double pad = 4.0 * std::numeric_limits<float>::epsilon() * std::max({std::abs(a), std::abs(b), 1.0});
        return Interval{a - pad, b + pad};
    };
    for (int c = 0; c < 3; ++c) domain.position[c] = mesh.vertexCount() ? widened(lo[c], hi[c]) : Interval{0.0, 0.0};
    for (int c = 0; c < 2; ++c) domain.uv[c] = mesh.vertexCount() ? widened(uvLo[c], uvHi[c]) : Interval{0.0, 0.0};
    // A normalised mix of unit directions can point anywhere their cone reaches: no tighter box is cheap.
    for (int c = 0; c < 3; ++c) domain.normal[c] = Interval{-1.0, 1.0};
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::dvec3 p[3], d[3];
        glm::dvec2 uv[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = mesh.indices[3 * t + std::size_t(k)];
            p[k] = mesh.positions[i];
            d[k] = mesh.displaceDirections[i];
            uv[k] = mesh.uvs[i];
        }
        domain.uvRate = std::max(domain.uvRate, triangleUvRate(p[1] - p[0], p[2] - p[0], uv[1] - uv[0], uv[2] - uv[0]));
        domain.normalRate = std::max(domain.normalRate, triangleDirectionRate(p, d));
    }
    return domain;
}

}  // namespace relevo
