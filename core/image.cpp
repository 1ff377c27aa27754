// Bilinear, repeating image sampling matching GL_LINEAR + GL_REPEAT.
#include "core/image.h"

#include <algorithm>
#include <cmath>

namespace relevo {

ImageSampler::ImageSampler(ImagePixels pixels) : pixels_(std::move(pixels)) {}

double ImageSampler::texel(int x, int y, int channel) const {
    const int w = pixels_.width, h = pixels_.height;
    x = ((x % w) + w) % w;
    y = ((y % h) + h) % h;
    const int row = h - 1 - y;  // GL's t axis runs bottom-up; the pixels are stored top row first
    const std::size_t index = (static_cast<std::size_t>(row) * w + x) * pixels_.channels + channel;
    return pixels_.data[index];
}

std::optional<ImageSampler::Cell> ImageSampler::cellAt(double u, double v, int channel) const {
    if (pixels_.width <= 0 || pixels_.height <= 0 || pixels_.channels <= 0) return std::nullopt;
    channel = std::clamp(channel, 0, pixels_.channels - 1);
    // A divide node can send inf/NaN here; GL samples those as something, we as 0 (never UB).
    if (!std::isfinite(u) || !std::isfinite(v)) return std::nullopt;
    // Wrap far coordinates first: float texel indices beyond int range would be undefined to convert.
    u -= std::floor(u);
    v -= std::floor(v);
    // Texel centres sit at (i + 0.5) / size.
    const double x = u * pixels_.width - 0.5, y = v * pixels_.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const int ix = static_cast<int>(std::fmod(x0, pixels_.width)), iy = static_cast<int>(std::fmod(y0, pixels_.height));
    return Cell{texel(ix, iy, channel), texel(ix + 1, iy, channel), texel(ix, iy + 1, channel),
                texel(ix + 1, iy + 1, channel), x - x0, y - y0};
}

double ImageSampler::sample(double u, double v, int channel) const {
    const auto cell = cellAt(u, v, channel);
    if (!cell) return 0.0;
    const auto& [a, b, c, d, fx, fy] = *cell;
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

std::array<double, 2> ImageSampler::sampleGradient(double u, double v, int channel) const {
    const auto cell = cellAt(u, v, channel);
    if (!cell) return {0.0, 0.0};
    const auto& [a, b, c, d, fx, fy] = *cell;
    // d fx / du = width, d fy / dv = height (the wrap u − floor(u) has slope 1 between integers).
    const double dfx = (b - a) * (1 - fy) + (d - c) * fy;
    const double dfy = (c * (1 - fx) + d * fx) - (a * (1 - fx) + b * fx);
    return {dfx * pixels_.width, dfy * pixels_.height};
}

Result<ImageHeader> ImageLoader::inspect(const std::string& path) {
    Result<std::shared_ptr<const ImageSampler>> image = load(path);
    if (!image) return std::move(image).error();
    const ImagePixels& p = (*image)->pixels();
    return ImageHeader{path, p.width, p.height, p.channels};
}

}  // namespace relevo
