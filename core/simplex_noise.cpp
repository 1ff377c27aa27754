#include "core/simplex_noise.h"

#include <cmath>

#include "core/lattice_hash.h"
#include "core/perlin.h"

namespace relevo {
namespace {

// Gustavson's 2D directions: the low 3 bits pick (±1, ±2) or (±2, ±1).
std::array<double, 2> gradient2(int hash) {
    const int h = hash & 7;
    const double su = (h & 1) ? -1.0 : 1.0, sv = (h & 2) ? -2.0 : 2.0;
    return h < 4 ? std::array<double, 2>{su, sv} : std::array<double, 2>{sv, su};
}

// One corner's kernel t⁴ (g·d), t = ½ − |d|² (0 where t ≤ 0), and its gradient t⁴ g − 8 t³ (g·d) d.
template <std::size_t N>
void addCorner(const std::array<double, N>& d, const std::array<double, N>& g, NoiseSample& s) {
    double t = 0.5, gd = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
        t -= d[i] * d[i];
        gd += g[i] * d[i];
    }
    if (t <= 0.0) return;
    const double t2 = t * t, t4 = t2 * t2;
    s.value += t4 * gd;
    for (std::size_t i = 0; i < N; ++i) s.gradient[i] += t4 * g[i] - 8.0 * t2 * t * gd * d[i];
}

}  // namespace

NoiseSample simplexNoise3(double x, double y, double z) {
    constexpr double F3 = 1.0 / 3.0, G3 = 1.0 / 6.0;
    const double s = (x + y + z) * F3;
    const double fi = std::floor(x + s), fj = std::floor(y + s), fk = std::floor(z + s);
    const double t = (fi + fj + fk) * G3;
    const std::array<double, 3> d0{x - (fi - t), y - (fj - t), z - (fk - t)};
    // Which simplex of the skewed cube: the order of d0's components (ties to the earlier axis).
    int i1, j1, k1, i2, j2, k2;
    if (d0[0] >= d0[1]) {
        if (d0[1] >= d0[2]) { i1 = 1; j1 = 0; k1 = 0; i2 = 1; j2 = 1; k2 = 0; }
        else if (d0[0] >= d0[2]) { i1 = 1; j1 = 0; k1 = 0; i2 = 1; j2 = 0; k2 = 1; }
        else { i1 = 0; j1 = 0; k1 = 1; i2 = 1; j2 = 0; k2 = 1; }
    } else {
        if (d0[1] < d0[2]) { i1 = 0; j1 = 0; k1 = 1; i2 = 0; j2 = 1; k2 = 1; }
        else if (d0[0] < d0[2]) { i1 = 0; j1 = 1; k1 = 0; i2 = 0; j2 = 1; k2 = 1; }
        else { i1 = 0; j1 = 1; k1 = 0; i2 = 1; j2 = 1; k2 = 0; }
    }
    const std::array<double, 3> d1{d0[0] - i1 + G3, d0[1] - j1 + G3, d0[2] - k1 + G3};
    const std::array<double, 3> d2{d0[0] - i2 + 2 * G3, d0[1] - j2 + 2 * G3, d0[2] - k2 + 2 * G3};
    const std::array<double, 3> d3{d0[0] - 1 + 3 * G3, d0[1] - 1 + 3 * G3, d0[2] - 1 + 3 * G3};
    const int I = lattice::wrap(fi), J = lattice::wrap(fj), K = lattice::wrap(fk);
    NoiseSample n;
    addCorner(d0, perlinGradientVector(lattice::hash3(I, J, K)), n);
    addCorner(d1, perlinGradientVector(lattice::hash3(I + i1, J + j1, K + k1)), n);
    addCorner(d2, perlinGradientVector(lattice::hash3(I + i2, J + j2, K + k2)), n);
    addCorner(d3, perlinGradientVector(lattice::hash3(I + 1, J + 1, K + 1)), n);
    n.value *= kSimplex3Scale;
    for (double& g : n.gradient) g *= kSimplex3Scale;
    return n;
}

NoiseSample simplexNoise2(double x, double y) {
    const double F2 = 0.5 * (std::sqrt(3.0) - 1.0), G2 = (3.0 - std::sqrt(3.0)) / 6.0;
    const double s = (x + y) * F2;
    const double fi = std::floor(x + s), fj = std::floor(y + s);
    const double t = (fi + fj) * G2;
    const std::array<double, 2> d0{x - (fi - t), y - (fj - t)};
    const int i1 = d0[0] > d0[1] ? 1 : 0, j1 = 1 - i1;
    const std::array<double, 2> d1{d0[0] - i1 + G2, d0[1] - j1 + G2};
    const std::array<double, 2> d2{d0[0] - 1 + 2 * G2, d0[1] - 1 + 2 * G2};
    const int I = lattice::wrap(fi), J = lattice::wrap(fj);
    NoiseSample n;
    addCorner(d0, gradient2(lattice::hash2(I, J)), n);
    addCorner(d1, gradient2(lattice::hash2(I + i1, J + j1)), n);
    addCorner(d2, gradient2(lattice::hash2(I + 1, J + 1)), n);
    n.value *= kSimplex2Scale;
    n.gradient[0] *= kSimplex2Scale;
    n.gradient[1] *= kSimplex2Scale;
    return n;
}

}  // namespace relevo
