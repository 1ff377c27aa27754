// Projection of an equirectangular map onto bands 0..2 and the irradiance it gives.
#include "core/spherical_harmonics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace relevo {
namespace {

constexpr double kPi = std::numbers::pi;
// The normalisation constants of the real basis functions.
const double k0 = 0.5 * std::sqrt(1.0 / kPi);
const double k1 = std::sqrt(3.0 / (4.0 * kPi));
const double k2 = 0.5 * std::sqrt(15.0 / kPi);
const double k20 = 0.25 * std::sqrt(5.0 / kPi);
const double k22 = 0.25 * std::sqrt(15.0 / kPi);

// Integrals over one row's band of z = cos θ (from its lower z1 to its upper z0), for dω = dz dφ.
struct RowIntegrals {
    double one, root, z, zz, zRoot;  // ∫ 1, ∫ √(1−z²), ∫ z, ∫ z², ∫ z √(1−z²)
};
// Integrals over one column's span of φ.
struct ColumnIntegrals {
    double one, cosine, sine, cosSin, cos2;  // ∫ 1, ∫ cos φ, ∫ sin φ, ∫ cos φ sin φ, ∫ cos 2φ
};

RowIntegrals rowIntegrals(double z0, double z1) {
    auto root = [](double z) { return 0.5 * (z * std::sqrt(std::max(0.0, 1.0 - z * z)) + std::asin(std::clamp(z, -1.0, 1.0))); };
    auto zRoot = [](double z) { return -std::pow(std::max(0.0, 1.0 - z * z), 1.5) / 3.0; };
    return {z0 - z1, root(z0) - root(z1), 0.5 * (z0 * z0 - z1 * z1), (z0 * z0 * z0 - z1 * z1 * z1) / 3.0, zRoot(z0) - zRoot(z1)};
}

ColumnIntegrals columnIntegrals(double p0, double p1) {
    const double s0 = std::sin(p0), s1 = std::sin(p1);
    return {p1 - p0, s1 - s0, std::cos(p0) - std::cos(p1), 0.5 * (s1 * s1 - s0 * s0), 0.5 * (std::sin(2.0 * p1) - std::sin(2.0 * p0))};
}

}  // namespace

std::array<double, 9> shBasis(const std::array<double, 3>& d) {
    const double x = d[0], y = d[1], z = d[2];
    return {k0, k1 * y, k1 * z, k1 * x, k2 * x * y, k2 * y * z, k20 * (3.0 * z * z - 1.0), k2 * x * z, k22 * (x * x - y * y)};
}

std::array<double, 3> equirectDirection(double u, double v) {
    const double phi = 2.0 * kPi * (u - 0.5), theta = kPi * v;
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

ShCoefficients projectRadiance(const ImagePixels& pixels) {
    ShCoefficients out{};
    const int w = pixels.width, h = pixels.height, channels = pixels.channels;
    if (w <= 0 || h <= 0 || channels <= 0 || pixels.data.size() < std::size_t(w) * std::size_t(h) * std::size_t(channels)) return out;
    std::vector<ColumnIntegrals> columns(static_cast<std::size_t>(w));
    for (int i = 0; i < w; ++i) columns[std::size_t(i)] = columnIntegrals(2.0 * kPi * (double(i) / w - 0.5), 2.0 * kPi * (double(i + 1) / w - 0.5));
    for (int j = 0; j < h; ++j) {
        const RowIntegrals r = rowIntegrals(std::cos(kPi * j / h), std::cos(kPi * (j + 1) / h));
        for (int i = 0; i < w; ++i) {
            const ColumnIntegrals& c = columns[std::size_t(i)];
            // Each basis function integrated over this texel's patch of the sphere.
            const double weight[9] = {k0 * r.one * c.one,         k1 * r.root * c.sine,          k1 * r.z * c.one,
                                      k1 * r.root * c.cosine,     k2 * (r.one - r.zz) * c.cosSin, k2 * r.zRoot * c.sine,
                                      k20 * (3.0 * r.zz - r.one) * c.one, k2 * r.zRoot * c.cosine, k22 * (r.one - r.zz) * c.cos2};
            const float* texel = &pixels.data[(std::size_t(j) * std::size_t(w) + std::size_t(i)) * std::size_t(channels)];
            for (int ch = 0; ch < 3; ++ch) {
                const double value = texel[std::min(ch, channels - 1)];
                for (int k = 0; k < 9; ++k) out[std::size_t(k)][std::size_t(ch)] += weight[k] * value;
            }
        }
    }
    return out;
}

ShCoefficients diffuseCoefficients(const ShCoefficients& radiance) {
    // Â_l / π per band.
    const double band[9] = {1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25};
    ShCoefficients out{};
    for (std::size_t k = 0; k < 9; ++k)
        for (std::size_t c = 0; c < 3; ++c) out[k][c] = band[k] * radiance[k][c];
    return out;
}

std::array<double, 3> irradiance(const ShCoefficients& radiance, const std::array<double, 3>& normal) {
    const ShCoefficients diffuse = diffuseCoefficients(radiance);
    const std::array<double, 9> y = shBasis(normal);
    std::array<double, 3> e{};
    for (std::size_t k = 0; k < 9; ++k)
        for (std::size_t c = 0; c < 3; ++c) e[c] += kPi * diffuse[k][c] * y[k];
    return e;
}

}  // namespace relevo
