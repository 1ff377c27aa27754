// Limits on everything that comes from outside, checked before use (docs/LIMITS.md lists them).
#pragma once
#include <cstddef>

namespace relevo::limits {

inline constexpr std::size_t kPresetFileBytes = 4 * 1024 * 1024;
inline constexpr int kJsonDepth = 32;
inline constexpr std::size_t kNodes = 2048;
inline constexpr std::size_t kLinks = 8192;
inline constexpr std::size_t kStringBytes = 1024;  // any string in a preset; node definitions may set less
inline constexpr int kMaxNodeId = 1'000'000;
inline constexpr int kTessLevel = 64;  // also clamped to GL_MAX_TESS_GEN_LEVEL at draw time
inline constexpr int kPatchesPerSide = 128;  // patch grid U and V
inline constexpr double kMinPixelsPerEdge = 0.5, kMaxPixelsPerEdge = 256.0;
inline constexpr int kPomSamples = 256;
inline constexpr double kHeightScale = 100.0;
// Images (app/image/oiio_image_loader.cpp; the side and channel limits are kMaxImageDimension and
// kMaxImageChannels there): at most this many bytes once decoded to float, e.g. 16384² × 1 channel
// or 8192² × 4. Also given to OpenImageIO as limits:imagesize_MB.
inline constexpr std::size_t kImageDecodedBytes = std::size_t(1) << 30;

}  // namespace relevo::limits
