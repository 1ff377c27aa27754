// Loading an environment map and preparing it for the renderer.
#include "core/environment_map.h"

#include <algorithm>

#include "core/limits.h"

namespace relevo {

ImagePixels halveImage(const ImagePixels& in) {
    ImagePixels out{(in.width + 1) / 2, (in.height + 1) / 2, in.channels, {}};
    out.data.assign(std::size_t(out.width) * std::size_t(out.height) * std::size_t(in.channels), 0.0f);
    const std::size_t channels = std::size_t(in.channels);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            float* o = &out.data[(std::size_t(y) * std::size_t(out.width) + std::size_t(x)) * channels];
            int count = 0;
            for (int sy = 2 * y; sy < std::min(2 * y + 2, in.height); ++sy)
                for (int sx = 2 * x; sx < std::min(2 * x + 2, in.width); ++sx, ++count)
                    for (std::size_t c = 0; c < channels; ++c) o[c] += in.data[(std::size_t(sy) * std::size_t(in.width) + std::size_t(sx)) * channels + c];
            for (std::size_t c = 0; c < channels; ++c) o[c] /= float(count);
        }
    return out;
}

Result<std::shared_ptr<const EnvironmentMap>> loadEnvironmentMap(ImageLoader& images, const std::string& path) {
    auto refused = [&](const std::string& why) { return Diagnostic::error(ErrorCode::Image, "cannot use environment map '" + path + "': " + why).inFile(path); };
    // The loader's own message names the file; it is said what the file was for.
    auto named = [&](const Diagnostic& d) { return Diagnostic::error(d.code, "environment map: " + d.message).inFile(path); };
    Result<ImageHeader> header = images.inspect(path);
    if (!header) return named(header.error());
    if (header->decodedBytes() > limits::kEnvironmentDecodedBytes)
        return refused(std::to_string(header->width) + " × " + std::to_string(header->height) + " × " + std::to_string(header->channels) +
                       " channels decode to more than " + std::to_string(limits::kEnvironmentDecodedBytes >> 20) + " MiB (docs/LIMITS.md)");
    if (header->width < 2 || header->height < 1) return refused("an environment map needs at least 2 × 1 texels");
    Result<std::shared_ptr<const ImageSampler>> image = images.load(path);
    if (!image) return named(image.error());
    const ImagePixels& source = (*image)->pixels();
    auto map = std::make_shared<EnvironmentMap>();
    map->path = path;
    // RGB (a grey image's first channel for all three: a second one is alpha), nothing below 0: no
    // light is negative.
    ImagePixels rgb{source.width, source.height, 3, {}};
    rgb.data.resize(std::size_t(source.width) * std::size_t(source.height) * 3);
    const std::size_t channels = std::size_t(std::max(source.channels, 1));
    for (std::size_t i = 0; i < std::size_t(source.width) * std::size_t(source.height); ++i)
        for (std::size_t c = 0; c < 3; ++c) {
            const float v = source.data[i * channels + (channels >= 3 ? c : 0)];
            rgb.data[i * 3 + c] = v > 0.0f ? v : 0.0f;  // also a NaN, had the loader let one through
        }
    while (rgb.width > limits::kEnvironmentTextureWidth) rgb = halveImage(rgb);
    map->radiance = projectRadiance(rgb);
    map->pixels = std::move(rgb);
    return std::shared_ptr<const EnvironmentMap>(std::move(map));
}

EnvironmentLighting environmentLighting(const EnvironmentMap& map, double strength) {
    EnvironmentLighting e;
    e.enabled = true;
    e.strength = strength;
    e.diffuse = diffuseCoefficients(map.radiance);
    return e;
}

}  // namespace relevo
