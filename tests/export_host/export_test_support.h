// What the export tests share: running relevo and the host, and reading PNGs (OpenImageIO only).
#pragma once
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/process.h"

namespace relevo::export_test {

inline std::string relevoCommand(const std::string& args) { return test::shellQuote(RELEVO_BINARY) + " " + args; }

// The shipped presets, sorted.
inline std::vector<std::filesystem::path> shippedPresets() {
    std::vector<std::filesystem::path> presets;
    for (const auto& e : std::filesystem::directory_iterator(std::string(RELEVO_SOURCE_DIR) + "/materials"))
        if (e.path().extension() == ".json") presets.push_back(e.path());
    std::sort(presets.begin(), presets.end());
    return presets;
}

struct Rgba8 {
    int width = 0, height = 0;
    std::vector<unsigned char> data;
};

inline Rgba8 readPng(const std::string& path) {
    Rgba8 image;
    auto in = OIIO::ImageInput::open(path);
    if (!in) return image;
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels != 4) return image;
    image.width = spec.width;
    image.height = spec.height;
    image.data.resize(static_cast<std::size_t>(spec.width) * spec.height * 4);
    if (!in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, image.data.data())) image.data.clear();
    return image;
}

}  // namespace relevo::export_test
