// The environment map's spherical-harmonic projection and irradiance (core/spherical_harmonics.h)
// against closed forms, and its loading and preparation (core/environment_map.h).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "core/environment_map.h"
#include "core/limits.h"
#include "core/spherical_harmonics.h"

namespace relevo {
namespace {

constexpr double kPi = std::numbers::pi;

// A w × h RGB map of radiance(direction of each texel's centre).
ImagePixels mapOf(int w, int h, const std::function<std::array<double, 3>(const std::array<double, 3>&)>& radiance) {
    ImagePixels p{w, h, 3, {}};
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const std::array<double, 3> l = radiance(equirectDirection((i + 0.5) / w, (j + 0.5) / h));
            for (double c : l) p.data.push_back(static_cast<float>(c));
        }
    return p;
}

std::array<double, 3> unit(double x, double y, double z) {
    const double n = std::sqrt(x * x + y * y + z * z);
    return {x / n, y / n, z / n};
}

TEST(SphericalHarmonics, TheMapsMiddleColumnLooksAlongXAndItsTopRowUp) {
    const auto middle = equirectDirection(0.5, 0.5), quarter = equirectDirection(0.75, 0.5), top = equirectDirection(0.3, 0.0);
    EXPECT_NEAR(middle[0], 1.0, 1e-15);
    EXPECT_NEAR(quarter[1], 1.0, 1e-15);  // azimuth grows from +x towards +y
    EXPECT_NEAR(top[2], 1.0, 1e-15);
}

// A constant radiance L gives E = π L at every normal, and nothing in bands 1 and 2: each texel's
// solid angle is integrated exactly, so the sphere's 4π is met to rounding.
TEST(SphericalHarmonics, AConstantMapGivesPiTimesItsRadianceEverywhere) {
    const ShCoefficients sh = projectRadiance(mapOf(64, 32, [](const auto&) { return std::array<double, 3>{0.5, 1.0, 2.0}; }));
    for (std::size_t k = 1; k < 9; ++k)
        for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(sh[k][c], 0.0, 1e-12) << "coefficient " << k;
    for (const auto& n : {unit(0, 0, 1), unit(0, 0, -1), unit(1, 0, 0), unit(-0.3, 0.8, 0.2), unit(0.1, -0.2, -0.9)}) {
        const std::array<double, 3> e = irradiance(sh, n);
        EXPECT_NEAR(e[0], kPi * 0.5, 1e-12);
        EXPECT_NEAR(e[1], kPi * 1.0, 1e-12);
        EXPECT_NEAR(e[2], kPi * 2.0, 1e-12);
    }
    // What the shaders read is E/π: the constant itself, so a white surface shows the map's radiance.
    const ShCoefficients d = diffuseCoefficients(sh);
    EXPECT_NEAR(d[0][1] * shBasis(unit(0, 0, 1))[0], 1.0, 1e-12);
}

// The upper hemisphere lit, the lower dark (the horizon falls between rows): ∫ Y00 = 2π Y00 and
// ∫ Y10 = π Y10 / z exactly, which midpoint weights per texel would miss by O(1/h²).
TEST(SphericalHarmonics, AHemisphereProjectsExactlyOnTexelsAlignedWithTheHorizon) {
    const ShCoefficients sh = projectRadiance(mapOf(16, 8, [](const auto& d) {
        const double l = d[2] > 0.0 ? 1.0 : 0.0;
        return std::array<double, 3>{l, l, l};
    }));
    EXPECT_NEAR(sh[0][0], 2.0 * kPi * shBasis({0, 0, 1})[0], 1e-13);
    EXPECT_NEAR(sh[2][0], kPi * shBasis({0, 0, 1})[2], 1e-13);
    EXPECT_NEAR(sh[1][0], 0.0, 1e-13);
    EXPECT_NEAR(sh[3][0], 0.0, 1e-13);
    // Its irradiance straight up is the whole hemisphere's cosine integral, π (bands 0..2 hold it exactly there).
    EXPECT_NEAR(irradiance(sh, {0, 0, 1})[0], kPi, 1e-12);
}

// Linear radiance a + b·(d·t) along an axis t: E(n) = π a + (2π/3) b (n·t), here along z and along x
// (which checks the azimuth convention too). Texels hold the value at their centre, so the map only
// approximates the linear function: within 1e-3 at 256 × 128.
TEST(SphericalHarmonics, LinearRadianceGivesTheClosedFormIrradiance) {
    for (int axis : {0, 2}) {
        const ShCoefficients sh = projectRadiance(mapOf(256, 128, [axis](const auto& d) {
            const double l = 1.0 + 0.5 * d[static_cast<std::size_t>(axis)];
            return std::array<double, 3>{l, 2.0 * l, 0.0};
        }));
        for (const auto& n : {unit(0, 0, 1), unit(1, 0, 0), unit(-1, 0, 0), unit(0.3, -0.5, 0.4), unit(0, 1, 0)}) {
            const double along = n[static_cast<std::size_t>(axis)];
            const std::array<double, 3> e = irradiance(sh, n);
            EXPECT_NEAR(e[0], kPi + 2.0 * kPi / 3.0 * 0.5 * along, 1e-3) << "axis " << axis;
            EXPECT_NEAR(e[1], 2.0 * (kPi + 2.0 * kPi / 3.0 * 0.5 * along), 2e-3) << "axis " << axis;
            EXPECT_NEAR(e[2], 0.0, 1e-12);
        }
    }
}

// z² lies in bands 0 and 2: E(n) = π/3 + π (3 n_z² − 1) / 12, which is exact (π/2 straight up:
// 2π ∫ z³ dz over [0, 1]; π/4 sideways).
TEST(SphericalHarmonics, QuadraticRadianceGivesTheClosedFormIrradiance) {
    const ShCoefficients sh = projectRadiance(mapOf(256, 128, [](const auto& d) {
        const double l = d[2] * d[2];
        return std::array<double, 3>{l, l, l};
    }));
    EXPECT_NEAR(irradiance(sh, {0, 0, 1})[0], kPi / 2.0, 1e-3);
    EXPECT_NEAR(irradiance(sh, {0, 0, -1})[0], kPi / 2.0, 1e-3);
    EXPECT_NEAR(irradiance(sh, {1, 0, 0})[0], kPi / 4.0, 1e-3);
    EXPECT_NEAR(irradiance(sh, {0, 1, 0})[0], kPi / 4.0, 1e-3);
}

TEST(SphericalHarmonics, AGreyMapLightsAllThreeChannels) {
    ImagePixels grey{8, 4, 1, std::vector<float>(32, 1.0f)};
    const ShCoefficients sh = projectRadiance(grey);
    EXPECT_NEAR(irradiance(sh, {0, 0, 1})[2], kPi, 1e-12);
}

// An in-memory loader for the environment's loading rules.
class MemoryLoader : public ImageLoader {
public:
    std::map<std::string, ImagePixels> images;
    std::map<std::string, ImageHeader> headers;  // files known by their header alone: load() fails the test
    Result<ImageHeader> inspect(const std::string& path) override {
        if (auto it = headers.find(path); it != headers.end()) return it->second;
        return ImageLoader::inspect(path);
    }
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override {
        if (headers.count(path)) ADD_FAILURE() << path << " was decoded";
        auto it = images.find(path);
        if (it == images.end()) return Diagnostic::error(ErrorCode::Image, "cannot read image '" + path + "': no such file");
        return std::make_shared<const ImageSampler>(it->second);
    }
};

TEST(EnvironmentMap, AMissingFileIsAnImageErrorNamingIt) {
    MemoryLoader loader;
    auto map = loadEnvironmentMap(loader, "/nowhere/sky.hdr");
    ASSERT_FALSE(map);
    EXPECT_EQ(map.error().code, ErrorCode::Image);
    EXPECT_NE(map.error().message.find("environment map"), std::string::npos) << map.error().message;
    EXPECT_NE(map.error().message.find("/nowhere/sky.hdr"), std::string::npos) << map.error().message;
}

TEST(EnvironmentMap, AMapOverTheBudgetIsRefusedOnItsHeader) {
    MemoryLoader loader;
    loader.headers["big.exr"] = ImageHeader{"big.exr", 8192, 4097, 4};  // one row over 512 MiB
    auto map = loadEnvironmentMap(loader, "big.exr");
    ASSERT_FALSE(map);
    EXPECT_NE(map.error().message.find("MiB"), std::string::npos) << map.error().message;
    EXPECT_NE(map.error().message.find("big.exr"), std::string::npos) << map.error().message;
}

TEST(EnvironmentMap, IsRgbNonNegativeAndHalvedToTheTextureWidth) {
    MemoryLoader loader;
    ImagePixels wide{2 * limits::kEnvironmentTextureWidth + 2, 3, 2, {}};  // grey + alpha, odd height
    for (int i = 0; i < wide.width * wide.height; ++i) {
        wide.data.push_back(i % 2 ? -1.0f : 3.0f);  // negative grey values become 0
        wide.data.push_back(0.25f);                 // alpha is not a colour
    }
    loader.images["wide.exr"] = wide;
    auto map = loadEnvironmentMap(loader, "wide.exr");
    ASSERT_TRUE(map) << map.error().message;
    const ImagePixels& p = (*map)->pixels;
    EXPECT_EQ(p.channels, 3);
    EXPECT_LE(p.width, limits::kEnvironmentTextureWidth);
    EXPECT_EQ(p.width, (limits::kEnvironmentTextureWidth + 2) / 2);  // (2W + 2) / 2 = W + 1 > W, halved again
    EXPECT_EQ(p.height, 1);
    for (float v : p.data) EXPECT_FLOAT_EQ(v, 1.5f);  // the mean of 3 and 0, in all three channels
    EXPECT_NEAR((*map)->radiance[0][0], 1.5 * 4.0 * kPi * shBasis({0, 0, 1})[0], 1e-9);
    const EnvironmentLighting lit = environmentLighting(**map, 0.5);
    EXPECT_TRUE(lit.enabled);
    EXPECT_EQ(lit.strength, 0.5);
    EXPECT_NEAR(lit.diffuse[0][2] * shBasis({1, 0, 0})[0], 1.5, 1e-9);
}

TEST(EnvironmentMap, HalvingAveragesTheTexelsEachOutputCovers) {
    const ImagePixels in{3, 1, 1, {1.0f, 3.0f, 8.0f}};
    const ImagePixels out = halveImage(in);
    ASSERT_EQ(out.width, 2);
    ASSERT_EQ(out.height, 1);
    EXPECT_FLOAT_EQ(out.data[0], 2.0f);
    EXPECT_FLOAT_EQ(out.data[1], 8.0f);
}

}  // namespace
}  // namespace relevo
