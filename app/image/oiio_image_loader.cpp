// OpenImageIO-backed image reading and writing with every error checked and reported with the file.
#include "app/image/oiio_image_loader.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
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

// The formats docs/LIMITS.md documents, and nothing else: each extension names one OpenImageIO reader
// (by its format name, so that ImageInput::create never guesses from the path and never falls back to
// another plugin), and the file's first bytes must be that format's signature.
struct ImageFormat {
    const char* oiioName;  // ImageInput::format_name()
    const char* label;     // for messages
};
constexpr ImageFormat kPng{"png", "PNG"}, kJpeg{"jpeg", "JPEG"}, kTiff{"tiff", "TIFF"}, kExr{"openexr", "OpenEXR"},
    kHdr{"hdr", "Radiance HDR"};
constexpr const char* kReadableFormats = "PNG (.png), JPEG (.jpg, .jpeg), TIFF (.tif, .tiff), OpenEXR (.exr), Radiance HDR (.hdr)";

// The format the path's extension names (case-insensitive), or null for any other extension.
const ImageFormat* formatOfExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".png") return &kPng;
    if (ext == ".jpg" || ext == ".jpeg") return &kJpeg;
    if (ext == ".tif" || ext == ".tiff") return &kTiff;
    if (ext == ".exr") return &kExr;
    if (ext == ".hdr") return &kHdr;
    return nullptr;
}

// Which of the readable formats the file's first bytes are the signature of, or null (another
// format, text, or too short). TIFF includes BigTIFF; Radiance files start with "#?" (e.g. #?RADIANCE).
const ImageFormat* formatOfContent(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char b[8] = {};
    in.read(reinterpret_cast<char*>(b), 8);
    const std::streamsize n = in.gcount();
    auto starts = [&](const char* magic, std::streamsize length) { return n >= length && std::memcmp(b, magic, static_cast<std::size_t>(length)) == 0; };
    if (starts("\x89PNG\r\n\x1a\n", 8)) return &kPng;
    if (starts("\xff\xd8\xff", 3)) return &kJpeg;
    if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4)) return &kTiff;
    if (starts("\x76\x2f\x31\x01", 4)) return &kExr;
    if (starts("#?", 2)) return &kHdr;
    return nullptr;
}

// Why the file at path is not one the documented reader may open, or nothing: checked before any
// OpenImageIO plugin sees the path.
std::optional<std::string> formatRefusal(const std::string& path, const ImageFormat*& format) {
    format = formatOfExtension(path);
    const std::string ext = std::filesystem::path(path).extension().string();
    if (!format)
        return (ext.empty() ? std::string("the file name has no extension") : "'" + ext + "' is not an image format Relevo reads") +
               "; it reads " + kReadableFormats;
    const ImageFormat* content = formatOfContent(path);
    if (content == format) return std::nullopt;
    if (content) return std::string("the file is ") + content->label + ", not " + format->label + " as its extension says";
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == 0 && !ec) return std::string("the file is empty");
    return std::string("not a ") + format->label + " file (it does not start with the " + format->label + " signature)";
}

// The header's problems against the per-image limits (decodedBytesLimit: the loader's), or nothing.
std::optional<std::string> specRefusal(const std::string& path, const OIIO::ImageSpec& spec, std::size_t decodedBytesLimit) {
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxImageDimension || spec.height > kMaxImageDimension)
        return "image '" + path + "' is " + std::to_string(spec.width) + "×" + std::to_string(spec.height) + "; the limit is " +
               std::to_string(kMaxImageDimension) + " on a side";
    if (spec.depth > 1)
        return "image '" + path + "' is a volume of " + std::to_string(spec.depth) + " slices; a height map is one";
    // A tile is decoded whole (OpenImageIO allocates one per read): it must fit the image's own limits.
    if (spec.tile_width > 0 &&
        (spec.tile_width > kMaxImageDimension || spec.tile_height <= 0 || spec.tile_height > kMaxImageDimension || spec.tile_depth > 1 ||
         ImageHeader{{}, spec.tile_width, spec.tile_height, std::max(spec.nchannels, 1)}.decodedBytes() > decodedBytesLimit))
        return "image '" + path + "' has tiles of " + std::to_string(spec.tile_width) + "×" + std::to_string(spec.tile_height) + "×" +
               std::to_string(spec.tile_depth) + " pixels; a tile is at most " + std::to_string(kMaxImageDimension) +
               " on a side, one slice deep and within the decoded-size limit";
    if (spec.nchannels <= 0 || spec.nchannels > kMaxImageChannels)
        return "image '" + path + "' has " + std::to_string(spec.nchannels) + " channels; a height map has 1 to " +
               std::to_string(kMaxImageChannels);
    const ImageHeader header{{}, spec.width, spec.height, spec.nchannels};
    if (header.decodedBytes() > decodedBytesLimit)
        return "image '" + path + "' is " + std::to_string(spec.width) + "×" + std::to_string(spec.height) + " with " +
               std::to_string(spec.nchannels) + " channels: " + std::to_string(header.decodedBytes() >> 20) +
               " MiB decoded; the limit is " + std::to_string(decodedBytesLimit >> 20) + " MiB";
    return std::nullopt;
}

// The file opened by the one reader its extension names, its header within the per-image limits; else
// an Image error naming the path. No pixel is decoded.
Result<std::unique_ptr<OIIO::ImageInput>> openChecked(const std::string& path, std::size_t decodedBytesLimit) {
    const auto refused = [&](const std::string& why) { return Diagnostic::error(ErrorCode::Image, "cannot read image '" + path + "': " + why); };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return refused(std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
    const ImageFormat* format = nullptr;
    std::optional<std::string> problem = formatRefusal(path, format);
    if (!problem && format == &kPng) problem = truncatedPng(path);
    if (problem) return refused(*problem);
    // create() given a bare format name makes that reader without opening anything (a file name would
    // let it pick by extension and, if that reader fails, try every other plugin on the file).
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::create(format->oiioName);
    OIIO::ImageSpec spec;
    // Values as stored: a height map's second channel is data, not an alpha to multiply the first by.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    if (!input || !input->open(path, spec, config)) return refused(oneLine(input ? input->geterror() : OIIO::geterror()));
    if (input->format_name() != std::string_view(format->oiioName))  // never expected: create() took the name
        return refused("read as '" + std::string(input->format_name()) + "', not " + format->label);
    if (auto refusal = specRefusal(path, input->spec(), decodedBytesLimit)) return Diagnostic::error(ErrorCode::Image, *refusal);
    return input;
}

}  // namespace

OiioImageLoader::OiioImageLoader(ImageCache& cache, std::size_t decodedBytesLimit)
    : cache_(cache), decodedBytesLimit_(decodedBytesLimit) {
    // Refuse absurd images before OIIO allocates for them (our own checks below are stricter), and
    // never let OIIO try other readers on a file (openChecked names the reader; this is the backstop).
    OIIO::attribute("limits:channels", kMaxImageChannels * 4);
    OIIO::attribute("limits:imagesize_MB", static_cast<int>(limits::kImageDecodedBytes >> 20));  // the process-wide backstop
    OIIO::attribute("try_all_readers", 0);
}

Result<ImageHeader> OiioImageLoader::inspect(const std::string& path) {
    const std::string identity = ImageCache::fileKey(path);
    if (auto cached = identity.empty() ? nullptr : cache_.find(identity)) {
        const ImagePixels& p = cached->pixels();
        return ImageHeader{identity, p.width, p.height, p.channels};
    }
    Result<std::unique_ptr<OIIO::ImageInput>> input = openChecked(path, decodedBytesLimit_);
    if (!input) return std::move(input).error();
    const OIIO::ImageSpec& spec = (*input)->spec();
    return ImageHeader{identity.empty() ? path : identity, spec.width, spec.height, spec.nchannels};
}

Result<std::shared_ptr<const ImageSampler>> OiioImageLoader::load(const std::string& path) {
    const std::string identity = ImageCache::fileKey(path);
    if (auto cached = identity.empty() ? nullptr : cache_.find(identity)) return cached;
    Result<std::unique_ptr<OIIO::ImageInput>> opened = openChecked(path, decodedBytesLimit_);
    if (!opened) return std::move(opened).error();
    const std::unique_ptr<OIIO::ImageInput>& input = *opened;
    const OIIO::ImageSpec& spec = input->spec();
    ImagePixels pixels;
    pixels.width = spec.width;
    pixels.height = spec.height;
    pixels.channels = spec.nchannels;
    // Decoded in bands of rows (about 16 MiB of floats; whole rows of tiles in a tiled file), so that
    // a tiny file with a huge header (found by fuzzing: 67 bytes claiming ~1 GiB) fails at its first
    // band, having cost what it holds rather than what it claims: the whole image is reserved only
    // once a first band has decoded. Each band is read in the file's own pixel format
    // (TypeDesc::UNKNOWN) and converted here, because asked for floats OIIO converts through a 64 MiB
    // buffer of its own at every call (channels of different formats, possible in OpenEXR, are left
    // to OIIO's conversion). OIIO can return true yet record an error (a truncated TIFF strip): both
    // are checked for every band.
    const std::size_t rowValues = static_cast<std::size_t>(pixels.width) * pixels.channels;
    int bandRows = static_cast<int>(std::clamp<std::size_t>((std::size_t(1) << 22) / rowValues, 1, pixels.height));
    if (spec.tile_width > 0) bandRows = (bandRows + spec.tile_height - 1) / spec.tile_height * spec.tile_height;  // whole tiles
    const bool oneFormat = spec.channelformats.empty();
    const OIIO::TypeDesc fileFormat = oneFormat ? spec.format : OIIO::TypeDesc::FLOAT;
    const OIIO::TypeDesc request = oneFormat ? OIIO::TypeDesc::UNKNOWN : OIIO::TypeDesc::FLOAT;
    const std::size_t bandValues = rowValues * static_cast<std::size_t>(std::min(bandRows, pixels.height));
    const std::unique_ptr<unsigned char[]> band(new unsigned char[bandValues * fileFormat.size()]);
    for (int y = 0; y < pixels.height; y += bandRows) {
        const int end = std::min(pixels.height, y + bandRows);
        const bool read = spec.tile_width > 0
                              ? input->read_tiles(0, 0, spec.x, spec.x + spec.width, spec.y + y, spec.y + end, spec.z, spec.z + 1, 0,
                                                  pixels.channels, request, band.get())
                              : input->read_scanlines(0, 0, spec.y + y, spec.y + end, spec.z, 0, pixels.channels, request, band.get());
        const std::string readError = input->geterror();
        if (!read || !readError.empty())
            return Diagnostic::error(ErrorCode::Image, "cannot read the pixels of image '" + path + "': " + oneLine(readError));
        if (y == 0) pixels.data.reserve(rowValues * static_cast<std::size_t>(pixels.height));
        const std::size_t at = pixels.data.size();
        const std::size_t values = rowValues * static_cast<std::size_t>(end - y);
        pixels.data.resize(at + values);
        if (!OIIO::convert_pixel_values(fileFormat, band.get(), OIIO::TypeDesc::FLOAT, pixels.data.data() + at, static_cast<int>(values)))
            return Diagnostic::error(ErrorCode::Image, "cannot read the pixels of image '" + path + "': its pixel format " +
                                                           fileFormat.c_str() + " cannot be converted to float");
    }
    // Every format is read through the float conversion above, so this covers them all: EXR and float
    // TIFF can hold NaN/inf, and a height map must not.
    for (float& v : pixels.data)
        if (!std::isfinite(v)) v = 0.0f;
    auto sampler = std::make_shared<const ImageSampler>(std::move(pixels));
    if (!identity.empty()) cache_.insert(identity, sampler);
    return sampler;
}

namespace {

// "cannot write image 'path': why", an Image error.
Diagnostic writeFailure(const std::string& path, const std::string& why) {
    return Diagnostic::error(ErrorCode::Image, "cannot write image '" + path + "': " + why);
}

// The encoded file's bytes, through an in-memory IOProxy: OIIO never opens a file by name.
Status encodeInMemory(OIIO::ImageOutput& output, const std::string& path, const OIIO::ImageSpec& spec, const ImagePixels& pixels,
                      std::vector<unsigned char>& bytes) {
    OIIO::Filesystem::IOVecOutput memory(bytes);
    if (!output.set_ioproxy(&memory) || !output.open(path, spec)) return writeFailure(path, oneLine(output.geterror()));
    const bool written = output.write_image(OIIO::TypeDesc::FLOAT, pixels.data.data());
    const bool closed = output.close();
    if (!written || !closed) return writeFailure(path, oneLine(output.geterror()));
    return {};
}

// For a format whose writer cannot use an IOProxy: encoded into a private folder (mkdtemp, mode 0700,
// so nobody can plant anything at the predictable name inside), then read back.
Status encodeThroughPrivateFolder(OIIO::ImageOutput& output, const std::string& path, const OIIO::ImageSpec& spec,
                                  const ImagePixels& pixels, std::vector<unsigned char>& bytes) {
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    if (!::mkdtemp(pattern.data()))
        return Diagnostic::error(ErrorCode::FileIo, "cannot write image '" + path + "': cannot create a temporary folder in '" +
                                                        folder.string() + "': " + std::strerror(errno));
    const std::filesystem::path privateFolder(pattern);
    const std::string encoded = (privateFolder / ("image" + target.extension().string())).string();
    bool ok = output.open(encoded, spec) && output.write_image(OIIO::TypeDesc::FLOAT, pixels.data.data());
    ok = output.close() && ok;
    Status status;
    if (!ok) status = writeFailure(path, oneLine(output.geterror()));
    else if (Result<std::string> contents = readFile(encoded, std::numeric_limits<std::size_t>::max())) bytes.assign(contents->begin(), contents->end());
    else status = std::move(contents).error();
    std::error_code ignored;
    std::filesystem::remove_all(privateFolder, ignored);
    return status;
}

}  // namespace

Status writeImage(const std::string& path, const ImagePixels& pixels, int bitsPerChannel, const AtomicWriteOptions& options) {
    // Refused targets are refused before the (possibly long) encoding.
    if (Status refusal = replaceRefusal(path, options); !refusal) return refusal;
    auto output = OIIO::ImageOutput::create(path);
    if (!output) return writeFailure(path, oneLine(OIIO::geterror()));
    OIIO::ImageSpec spec(pixels.width, pixels.height, pixels.channels,
                               bitsPerChannel > 16  ? OIIO::TypeDesc::FLOAT
                               : bitsPerChannel > 8 ? OIIO::TypeDesc::UINT16
                                                    : OIIO::TypeDesc::UINT8);
    // A fixed date: OpenEXR's writer otherwise stamps the current time, and the same pixels should
    // give the same bytes (an export written twice is identical).
    spec.attribute("DateTime", "1970:01:01 00:00:00");
    std::vector<unsigned char> bytes;
    Status encoded = output->supports("ioproxy") ? encodeInMemory(*output, path, spec, pixels, bytes)
                                                 : encodeThroughPrivateFolder(*output, path, spec, pixels, bytes);
    if (!encoded) return encoded;
    // One writer for every file: mkstemp, write, fsync, rename; the old image survives any failure.
    return writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), {}, options);
}

bool isReadableImagePath(const std::string& path) { return formatOfExtension(path) != nullptr; }

}  // namespace relevo
