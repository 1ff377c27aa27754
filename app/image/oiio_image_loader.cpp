// OpenImageIO-backed image reading and writing with every error checked and reported with the file.
#include "app/image/oiio_image_loader.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

namespace relevo {

OiioImageLoader::OiioImageLoader() {
    // Refuse absurd images before OIIO allocates for them.
    OIIO::attribute("limits:channels", kMaxImageChannels * 4);
    OIIO::attribute("limits:imagesize_MB", 4096);
}

std::shared_ptr<const ImageSampler> OiioImageLoader::load(const std::string& path, std::string& error) {
    if (auto it = cache_.find(path); it != cache_.end()) return it->second;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = "cannot read image '" + path + "': no such file";
        return nullptr;
    }
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
        error = "cannot read image '" + path + "': " + OIIO::geterror();
        return nullptr;
    }
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxImageDimension || spec.height > kMaxImageDimension) {
        error = "image '" + path + "' is " + std::to_string(spec.width) + "×" + std::to_string(spec.height) +
                "; the limit is " + std::to_string(kMaxImageDimension) + " on a side";
        return nullptr;
    }
    if (spec.nchannels <= 0) {
        error = "image '" + path + "' has no channels";
        return nullptr;
    }
    ImagePixels pixels;
    pixels.width = spec.width;
    pixels.height = spec.height;
    pixels.channels = std::min(spec.nchannels, kMaxImageChannels);
    pixels.data.resize(static_cast<std::size_t>(pixels.width) * pixels.height * pixels.channels);
    if (!input->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::FLOAT, pixels.data.data())) {
        error = "cannot read the pixels of image '" + path + "': " + input->geterror();
        return nullptr;
    }
    for (float& v : pixels.data)
        if (!std::isfinite(v)) v = 0.0f;  // float formats can hold NaN/inf; a height map must not
    auto sampler = std::make_shared<const ImageSampler>(std::move(pixels));
    cache_[path] = sampler;
    return sampler;
}

bool writeImage(const std::string& path, const ImagePixels& pixels, int bitsPerChannel, std::string& error) {
    const std::filesystem::path target(path);
    const std::string temp = (target.has_parent_path() ? target.parent_path() / "" : std::filesystem::path()).string() + "." +
                             target.filename().string() + ".tmp" + std::to_string(::getpid()) + target.extension().string();
    auto output = OIIO::ImageOutput::create(path);
    if (!output) {
        error = "cannot write image '" + path + "': " + OIIO::geterror();
        return false;
    }
    OIIO::ImageSpec spec(pixels.width, pixels.height, pixels.channels,
                         bitsPerChannel > 8 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    if (!output->open(temp, spec)) {
        error = "cannot write image '" + path + "': " + output->geterror();
        return false;
    }
    const bool written = output->write_image(OIIO::TypeDesc::FLOAT, pixels.data.data());
    const bool closed = output->close();
    if (!written || !closed) {
        error = "cannot write image '" + path + "': " + output->geterror();
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        return false;
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        error = "cannot write image '" + path + "': " + ec.message();
        std::filesystem::remove(temp, ec);
        return false;
    }
    return true;
}

}  // namespace relevo
