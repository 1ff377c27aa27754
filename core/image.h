// Height-map images as core sees them: decoded pixels and their sampling. Decoding is app/'s job
// (OpenImageIO), behind ImageLoader, so core stays free of image libraries.
#pragma once
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"

namespace relevo {

struct ImagePixels {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> data;  // row-major, top row first, channels interleaved, values in [0, 1]
};

// Samples like an OpenGL texture with GL_LINEAR filtering and GL_REPEAT wrapping, so the CPU
// evaluator and the GPU agree. uv (0,0) is the image's bottom-left corner, as in GL.
class ImageSampler {
public:
    explicit ImageSampler(ImagePixels pixels);
    double sample(double u, double v, int channel) const;  // channel beyond the image's: last one
    // (∂/∂u, ∂/∂v) of sample(): the derivative of the bilinear blend within the cell sample() uses. It
    // jumps where the texel-space coordinate s = u·width − ½ crosses an integer (at texel centres, the
    // edges of the bilinear cells); there cell = floor(s) is the cell on the +u (+v) side, so the
    // one-sided derivative from above is taken. (0, 0) wherever sample() gives 0 for a non-finite uv.
    std::array<double, 2> sampleGradient(double u, double v, int channel) const;
    const ImagePixels& pixels() const { return pixels_; }

private:
    // The bilinear cell sample() reads at (u, v): its four texels and the position inside it.
    struct Cell {
        double a, b, c, d;  // texels (x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)
        double fx, fy;      // in [0, 1)
    };
    std::optional<Cell> cellAt(double u, double v, int channel) const;  // empty: sample() is 0 there
    double texel(int x, int y, int channel) const;
    ImagePixels pixels_;
};

// What an image file's header says, read without decoding a pixel: enough to check budgets first.
struct ImageHeader {
    std::string identity;  // equal for two paths of one file (hard links, symbolic links)
    int width = 0;
    int height = 0;
    int channels = 0;
    // What decoding allocates and keeps: float per channel (ImagePixels), and the same again as a GL
    // texture when rendering (uploadTexture keeps the channel count).
    std::size_t decodedBytes() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels) * sizeof(float);
    }
};

class ImageLoader {
public:
    virtual ~ImageLoader() = default;
    // The image (never null), or why it cannot be read (ErrorCode::Image, the message naming the
    // file). Paths of one file (ImageHeader::identity) give the same sampler, decoded once.
    virtual Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) = 0;
    // The file's header, every per-image check done, no pixel decoded; or why it would be refused, as
    // load() says. This default, for loaders whose images are in memory already, describes load()'s
    // result, its identity the path.
    virtual Result<ImageHeader> inspect(const std::string& path);
};

}  // namespace relevo
