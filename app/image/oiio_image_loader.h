// Image files through OpenImageIO: the ImageLoader core/ uses for height maps, and 16-bit writing for bakes.
#pragma once
#include <map>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "core/image.h"

namespace relevo {

inline constexpr int kMaxImageDimension = 16384;
inline constexpr int kMaxImageChannels = 4;

class OiioImageLoader : public ImageLoader {
public:
    OiioImageLoader();
    // Decodes the whole image to float, checking every step (format, open, spec limits, pixel read).
    // Only PNG, JPEG, TIFF, OpenEXR and Radiance HDR, chosen by the extension and confirmed by the
    // file's signature, each through its own OpenImageIO reader and no other (docs/LIMITS.md, "Images").
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override;
    // The same checks on the header alone; the identity is the file's (st_dev, st_ino).
    Result<ImageHeader> inspect(const std::string& path) override;

private:
    std::map<std::string, std::shared_ptr<const ImageSampler>> cache_;  // by file identity: one decode per file
};

// Writes pixels (values in [0, 1], top row first) as an image whose format follows the extension, with
// 8 or 16 bits per channel. Encoded in memory, then saved by writeFileAtomically (options.force as
// there). An Image error when it cannot be encoded; writeFileAtomically's when it cannot be saved.
Status writeImage(const std::string& path, const ImagePixels& pixels, int bitsPerChannel, const AtomicWriteOptions& options = {});
// Editor form, for app/editor/editor_app.cpp until it takes the Status form (issue #16 item 5).
inline bool writeImage(const std::string& path, const ImagePixels& pixels, int bitsPerChannel, std::string& error,
                       const AtomicWriteOptions& options = {}) {
    Status written = writeImage(path, pixels, bitsPerChannel, options);
    if (!written) error = locatedMessage(written.error());
    return written.ok();
}

}  // namespace relevo
