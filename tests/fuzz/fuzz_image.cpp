// libFuzzer target: arbitrary bytes as an image file (named .png, .exr or .tif after its magic bytes,
// else by size) through OiioImageLoader, which must refuse or decode without crashing or overreading.
// Images are capped at 256 KiB decoded (the product's limit is 1 GiB, tested in tests/hostile/): under
// ASan every large allocation a forged header asks of a reader costs page faults and shadow
// poisoning (hundreds of MiB kept this target at ~300 inputs/s; 4 MiB at ~2 400), so with the cap the
// time goes to the decoders' parsing. A header over the cap still goes through open and the refusal.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "app/image/image_cache.h"
#include "app/image/oiio_image_loader.h"

constexpr std::size_t kDecodedBytesLimit = std::size_t(256) << 10;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const char* extension = nullptr;
    if (size >= 4 && std::memcmp(data, "\x89PNG", 4) == 0) extension = ".png";
    else if (size >= 4 && std::memcmp(data, "\x76\x2f\x31\x01", 4) == 0) extension = ".exr";
    else if (size >= 2 && (std::memcmp(data, "II", 2) == 0 || std::memcmp(data, "MM", 2) == 0)) extension = ".tif";
    else extension = size % 3 == 0 ? ".png" : size % 3 == 1 ? ".exr" : ".tif";
    static const std::string folder = [] {
        const auto dir = std::filesystem::temp_directory_path() / ("relevo-fuzz-image-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return dir.string();
    }();
    const std::string path = folder + "/input" + extension;
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        if (size) std::fwrite(data, 1, size, f);
        std::fclose(f);
    } else {
        std::abort();
    }
    relevo::ImageCache cache(kDecodedBytesLimit);  // a fresh one: nothing cached between inputs
    relevo::OiioImageLoader loader(cache, kDecodedBytesLimit);
    auto loaded = loader.load(path);
    if (!loaded) {
        if (loaded.error().message.empty() || loaded.error().code != relevo::ErrorCode::Image) std::abort();  // a refusal must say why
    } else {
        const std::shared_ptr<const relevo::ImageSampler>& image = *loaded;
        const relevo::ImagePixels& p = image->pixels();
        if (p.width <= 0 || p.height <= 0 || p.channels <= 0 || p.channels > relevo::kMaxImageChannels ||
            p.data.size() != static_cast<std::size_t>(p.width) * p.height * p.channels)
            std::abort();
        for (int c = 0; c < p.channels; ++c) {
            const double v = image->sample(0.3, 0.7, c);
            if (!std::isfinite(v)) std::abort();
        }
    }
    std::filesystem::remove(path);
    return 0;
}
