// Reference normals at pixels, rendered normals read back, and their angular errors; see fidelity.h.
#include "core/fidelity.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <numbers>
#include <thread>

namespace relevo {

namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

glm::dvec3 unproject(const glm::dmat4& inverseViewProjection, double x, double y, double z) {
    const glm::dvec4 p = inverseViewProjection * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w;
}

// The q-quantile of sorted values, linear between order statistics.
double quantile(const std::vector<double>& sorted, double q) {
    if (sorted.empty()) return 0.0;
    const double position = q * static_cast<double>(sorted.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(position));
    if (i + 1 >= sorted.size()) return sorted.back();
    const double f = position - static_cast<double>(i);
    return sorted[i] + (sorted[i + 1] - sorted[i]) * f;
}

}  // namespace

std::vector<std::array<int, 2>> selectPixels(int width, int height, const PixelSubset& subset) {
    std::vector<std::array<int, 2>> pixels;
    if (width <= 0 || height <= 0) return pixels;
    if (subset.stride > 0) {
        const int first = subset.stride / 2;
        for (int y = first; y < height; y += subset.stride)
            for (int x = first; x < width; x += subset.stride) pixels.push_back({x, y});
        return pixels;
    }
    if (subset.count <= 0) return pixels;
    const std::uint64_t total = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    std::vector<bool> taken(static_cast<std::size_t>(total), false);
    if (static_cast<std::uint64_t>(subset.count) >= total) {
        std::fill(taken.begin(), taken.end(), true);
    } else {
        std::uint64_t state = subset.seed;
        for (int n = 0; n < subset.count;) {
            const std::size_t index = static_cast<std::size_t>(splitmix64(state) % total);
            if (taken[index]) continue;
            taken[index] = true;
            ++n;
        }
    }
    const std::size_t w = static_cast<std::size_t>(width);
    for (std::size_t i = 0; i < taken.size(); ++i)
        if (taken[i]) pixels.push_back({static_cast<int>(i % w), static_cast<int>(i / w)});
    return pixels;
}

Ray pixelRay(const glm::dmat4& inverseViewProjection, int width, int height, int x, int y) {
    const double nx = (static_cast<double>(x) + 0.5) / static_cast<double>(width) * 2.0 - 1.0;
    const double ny = (static_cast<double>(y) + 0.5) / static_cast<double>(height) * 2.0 - 1.0;
    const glm::dvec3 nearPoint = unproject(inverseViewProjection, nx, ny, -1.0);
    const glm::dvec3 farPoint = unproject(inverseViewProjection, nx, ny, 1.0);
    const glm::dvec3 span = farPoint - nearPoint;
    const double len = glm::length(span);
    const glm::dvec3 direction = span / len;
    Ray ray;
    ray.origin = {nearPoint.x, nearPoint.y, nearPoint.z};
    ray.direction = {direction.x, direction.y, direction.z};
    ray.tMin = 0.0;
    ray.tMax = len;
    return ray;
}

std::vector<FidelitySample> castFidelitySamples(const DisplacedSurface& surface, const glm::dmat4& inverseViewProjection,
                                                int width, int height, std::span<const std::array<int, 2>> pixels,
                                                const RayCastOptions& options, int threads) {
    std::vector<FidelitySample> samples(pixels.size());
    auto job = [&](std::size_t i) {
        FidelitySample& s = samples[i];
        s.x = pixels[i][0];
        s.y = pixels[i][1];
        if (const auto hit = surface.intersect(pixelRay(inverseViewProjection, width, height, s.x, s.y), options)) {
            s.hit = true;
            s.normal = hit->normal;
            s.position = hit->position;
        }
    };
    unsigned count = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
    count = static_cast<unsigned>(std::min<std::size_t>(count, std::max<std::size_t>(1, pixels.size())));
    if (count <= 1) {
        for (std::size_t i = 0; i < pixels.size(); ++i) job(i);
        return samples;
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < count; ++t)
        pool.emplace_back([&] {
            for (std::size_t i = next++; i < pixels.size(); i = next++) job(i);
        });
    for (std::thread& t : pool) t.join();
    return samples;
}

std::array<double, 3> decodeNormal(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::array<double, 3> n{static_cast<double>(r) / 255.0 * 2.0 - 1.0, static_cast<double>(g) / 255.0 * 2.0 - 1.0,
                            static_cast<double>(b) / 255.0 * 2.0 - 1.0};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0.0)
        for (double& c : n) c /= len;
    return n;
}

std::vector<FidelitySample> readRenderedNormals(const NormalImage& image, std::span<const std::array<int, 2>> pixels) {
    std::vector<FidelitySample> samples;
    samples.reserve(pixels.size());
    const int channels = image.channels;
    const std::size_t rowBytes = static_cast<std::size_t>(std::max(image.width, 0)) * static_cast<std::size_t>(std::max(channels, 0));
    const int compared = std::min(channels, 4);
    for (const auto& p : pixels) {
        FidelitySample s;
        s.x = p[0];
        s.y = p[1];
        if (channels >= 3 && s.x >= 0 && s.x < image.width && s.y >= 0 && s.y < image.height) {
            const int row = image.bottomRowFirst ? s.y : image.height - 1 - s.y;
            const std::size_t at = static_cast<std::size_t>(row) * rowBytes + static_cast<std::size_t>(s.x) * static_cast<std::size_t>(channels);
            if (at + static_cast<std::size_t>(channels) <= image.pixels.size()) {
                const std::uint8_t* px = image.pixels.data() + at;
                bool background = true;
                for (int c = 0; c < compared; ++c)
                    if (px[c] != image.background[static_cast<std::size_t>(c)]) background = false;
                if (!background) {
                    s.hit = true;
                    s.normal = decodeNormal(px[0], px[1], px[2]);
                }
            }
        }
        samples.push_back(s);
    }
    return samples;
}

double angleDegrees(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const std::array<double, 3> c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double sine = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return std::atan2(sine, cosine) * 180.0 / std::numbers::pi;
}

NormalComparison compareNormals(std::span<const FidelitySample> reference, std::span<const FidelitySample> rendered) {
    NormalComparison result;
    std::map<std::array<int, 2>, const FidelitySample*> byPixel;
    for (const FidelitySample& s : rendered) byPixel.emplace(std::array<int, 2>{s.x, s.y}, &s);
    for (const FidelitySample& r : reference) {
        const auto found = byPixel.find({r.x, r.y});
        if (found == byPixel.end()) {
            ++result.unmatched;
            continue;
        }
        const FidelitySample& g = *found->second;
        if (r.hit && g.hit) {
            ++result.bothHit;
            result.errorsDegrees.push_back(angleDegrees(r.normal, g.normal));
            result.pixels.push_back({r.x, r.y});
        } else if (r.hit) {
            ++result.referenceOnly;
        } else if (g.hit) {
            ++result.renderOnly;
        }
    }
    std::vector<double> sorted = result.errorsDegrees;
    std::sort(sorted.begin(), sorted.end());
    result.median = quantile(sorted, 0.5);
    result.p95 = quantile(sorted, 0.95);
    result.max = sorted.empty() ? 0.0 : sorted.back();
    return result;
}

}  // namespace relevo
