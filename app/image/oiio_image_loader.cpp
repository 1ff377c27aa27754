// OpenImageIO-backed image reading and writing with every error checked and reported with the file.
#include "app/image/oiio_image_loader.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <stdlib.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <vector>

#include "core/atomic_file.h"
#include "core/limits.h"

namespace relevo {

namespace {

// OIIO's messages may span several lines (libpng adds "PNG library error"): one line per diagnostic.
std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
    return text.empty() ? "unknown error" : text;
}

// A PNG whose chunks run past the end of the file. OpenImageIO 2.4's PNG reader longjmps out of
// libpng when it hits the end of the file, leaking its error string (and printing libpng noise), so a
// truncated PNG is refused here, from the chunk lengths alone, before OpenImageIO sees it.
std::optional<std::string> truncatedPng(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char signature[8];
    if (!in.read(signature, 8) || std::memcmp(signature, "\x89PNG\r\n\x1a\n", 8) != 0) return std::nullopt;  // not a PNG
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::uint64_t>(in.tellg());
    std::uint64_t at = 8;
    for (;;) {
        unsigned char header[8];
        in.seekg(static_cast<std::streamoff>(at));
        if (!in.read(reinterpret_cast<char*>(header), 8)) return "truncated PNG: no IEND chunk";
        const std::uint64_t length = (std::uint64_t(header[0]) << 24) | (header[1] << 16) | (header[2] << 8) | header[3];
        if (at + 12 + length > size)
            return "truncated PNG: chunk '" + std::string(reinterpret_cast<char*>(header) + 4, 4) + "' runs past the end of the file";
        if (std::memcmp(header + 4, "IEND", 4) == 0) return std::nullopt;
        at += 12 + length;
    }
}

}  // namespace

OiioImageLoader::OiioImageLoader() {
    // Refuse absurd images before OIIO allocates for them (our own checks below are stricter).
    OIIO::attribute("limits:channels", kMaxImageChannels * 4);
    OIIO::attribute("limits:imagesize_MB", static_cast<int>(limits::kImageDecodedBytes >> 20));
}

std::shared_ptr<const ImageSampler> OiioImageLoader::load(const std::string& path, std::string& error) {
    if (auto it = cache_.find(path); it != cache_.end()) return it->second;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = "cannot read image '" + path + "': " + (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
        return nullptr;
    }
    if (auto problem = truncatedPng(path)) {
        error = "cannot read image '" + path + "': " + *problem;
        return nullptr;
    }
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
        error = "cannot read image '" + path + "': " + oneLine(OIIO::geterror());
        return nullptr;
    }
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxImageDimension || spec.height > kMaxImageDimension) {
        error = "image '" + path + "' is " + std::to_string(spec.width) + "×" + std::to_string(spec.height) +
                "; the limit is " + std::to_string(kMaxImageDimension) + " on a side";
        return nullptr;
    }
    if (spec.nchannels <= 0 || spec.nchannels > kMaxImageChannels) {
        error = "image '" + path + "' has " + std::to_string(spec.nchannels) + " channels; a height map has 1 to " +
                std::to_string(kMaxImageChannels);
        return nullptr;
    }
    const std::size_t decodedBytes = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                                     static_cast<std::size_t>(spec.nchannels) * sizeof(float);
    if (decodedBytes > limits::kImageDecodedBytes) {
        error = "image '" + path + "' is " + std::to_string(spec.width) + "×" + std::to_string(spec.height) + " with " +
                std::to_string(spec.nchannels) + " channels: " + std::to_string(decodedBytes >> 20) +
                " MiB decoded; the limit is " + std::to_string(limits::kImageDecodedBytes >> 20) + " MiB";
        return nullptr;
    }
    ImagePixels pixels;
    pixels.width = spec.width;
    pixels.height = spec.height;
    pixels.channels = spec.nchannels;
    // Decoded in bands of rows, so that a tiny file with a huge header (found by fuzzing: 67 bytes
    // claiming ~1 GiB) fails at its first band instead of after filling the whole buffer. OIIO can
    // return true yet record an error (a truncated TIFF strip): both are checked for every band.
    const std::size_t rowFloats = static_cast<std::size_t>(pixels.width) * pixels.channels;
    pixels.data.reserve(rowFloats * pixels.height);
    std::vector<float> band;
    for (int y = 0; y < pixels.height; y += 64) {
        const int end = std::min(pixels.height, y + 64);
        band.resize(rowFloats * static_cast<std::size_t>(end - y));
        const bool read = input->read_scanlines(0, 0, spec.y + y, spec.y + end, spec.z, 0, pixels.channels,
                                                OIIO::TypeDesc::FLOAT, band.data());
        const std::string readError = input->geterror();
        if (!read || !readError.empty()) {
            error = "cannot read the pixels of image '" + path + "': " + oneLine(readError);
            return nullptr;
        }
        pixels.data.insert(pixels.data.end(), band.begin(), band.end());
    }
    for (float& v : pixels.data)
        if (!std::isfinite(v)) v = 0.0f;  // float formats can hold NaN/inf; a height map must not
    auto sampler = std::make_shared<const ImageSampler>(std::move(pixels));
    cache_[path] = sampler;
    return sampler;
}

namespace {

// The encoded file's bytes, through an in-memory IOProxy: OIIO never opens a file by name.
bool encodeInMemory(OIIO::ImageOutput& output, const std::string& path, const OIIO::ImageSpec& spec,
                    const ImagePixels& pixels, std::vector<unsigned char>& bytes, std::string& error) {
    OIIO::Filesystem::IOVecOutput memory(bytes);
    if (!output.set_ioproxy(&memory) || !output.open(path, spec)) {
        error = "cannot write image '" + path + "': " + oneLine(output.geterror());
        return false;
    }
    const bool written = output.write_image(OIIO::TypeDesc::FLOAT, pixels.data.data());
    const bool closed = output.close();
    if (!written || !closed) {
        error = "cannot write image '" + path + "': " + oneLine(output.geterror());
        return false;
    }
    return true;
}

// For a format whose writer cannot use an IOProxy: encoded into a private folder (mkdtemp, mode 0700,
// so nobody can plant anything at the predictable name inside), then read back.
bool encodeThroughPrivateFolder(OIIO::ImageOutput& output, const std::string& path, const OIIO::ImageSpec& spec,
                                const ImagePixels& pixels, std::vector<unsigned char>& bytes, std::string& error) {
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    if (!::mkdtemp(pattern.data())) {
        error = "cannot write image '" + path + "': cannot create a temporary folder in '" + folder.string() + "': " +
                std::strerror(errno);
        return false;
    }
    const std::filesystem::path privateFolder(pattern);
    const std::string encoded = (privateFolder / ("image" + target.extension().string())).string();
    bool ok = output.open(encoded, spec) && output.write_image(OIIO::TypeDesc::FLOAT, pixels.data.data());
    ok = output.close() && ok;
    std::string contents;
    if (!ok) error = "cannot write image '" + path + "': " + oneLine(output.geterror());
    else if (!readFile(encoded, contents, error, std::numeric_limits<std::size_t>::max())) ok = false;
    else bytes.assign(contents.begin(), contents.end());
    std::error_code ignored;
    std::filesystem::remove_all(privateFolder, ignored);
    return ok;
}

}  // namespace

bool writeImage(const std::string& path, const ImagePixels& pixels, int bitsPerChannel, std::string& error,
                const AtomicWriteOptions& options) {
    // Refused targets are refused before the (possibly long) encoding.
    if (std::string refusal = replaceRefusal(path, options); !refusal.empty()) {
        error = refusal;
        return false;
    }
    auto output = OIIO::ImageOutput::create(path);
    if (!output) {
        error = "cannot write image '" + path + "': " + oneLine(OIIO::geterror());
        return false;
    }
    const OIIO::ImageSpec spec(pixels.width, pixels.height, pixels.channels,
                               bitsPerChannel > 8 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    std::vector<unsigned char> bytes;
    const bool encoded = output->supports("ioproxy") ? encodeInMemory(*output, path, spec, pixels, bytes, error)
                                                     : encodeThroughPrivateFolder(*output, path, spec, pixels, bytes, error);
    if (!encoded) return false;
    // One writer for every file: mkstemp, write, fsync, rename; the old image survives any failure.
    return writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), error, {},
                               options);
}

}  // namespace relevo
