// Image files through OpenImageIO: the ImageLoader core/ uses for height maps, and 16-bit writing for bakes.
#pragma once
#include <memory>
#include <string>

#include "app/image/image_cache.h"
#include "core/atomic_file.h"
#include "core/image.h"
#include "core/limits.h"

namespace relevo {

inline constexpr int kMaxImageDimension = 16384;
inline constexpr int kMaxImageChannels = 4;

class OiioImageLoader : public ImageLoader {
public:
    // Decoded images are kept in cache (the process's shared one unless a test gives its own). An image
    // whose decoded size exceeds decodedBytesLimit is refused from its header (the fuzz target lowers it
    // so that its time goes to the decoders rather than to allocating for what a header claims).
    explicit OiioImageLoader(ImageCache& cache = ImageCache::shared(), std::size_t decodedBytesLimit = limits::kImageDecodedBytes);
    // Decodes the whole image to float, checking every step (format, open, spec limits, pixel read).
    // Only PNG, JPEG, TIFF, OpenEXR and Radiance HDR, chosen by the extension and confirmed by the
    // file's signature, each through its own OpenImageIO reader and no other (docs/LIMITS.md, "Images").
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override;
    // The same checks on the header alone; the identity is the file's version (ImageCache::fileKey).
    Result<ImageHeader> inspect(const std::string& path) override;

private:
    ImageCache& cache_;  // by file version: one decode per file, again when it changes
    std::size_t decodedBytesLimit_;
};

// Writes pixels (values in [0, 1], top row first) as an image whose format follows the extension, with
// 8 or 16 bits per channel, or 32 (float: for OpenEXR). Encoded in memory, then saved by writeFileAtomically (options.force as
// there). An Image error when it cannot be encoded; writeFileAtomically's when it cannot be saved.
// Whether the path's extension (any case) names a format the loader reads: .png, .jpg, .jpeg, .tif,
// .tiff, .exr, .hdr (the one list; the editor's drop and file picker ask this).
bool isReadableImagePath(const std::string& path);

Status writeImage(const std::string& path, const ImagePixels& pixels, int bitsPerChannel, const AtomicWriteOptions& options = {});

}  // namespace relevo
