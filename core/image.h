// Height-map images as core sees them: decoded pixels and their sampling. Decoding is app/'s job
// (OpenImageIO), behind ImageLoader, so core stays free of image libraries.
#pragma once
#include <memory>
#include <string>
#include <vector>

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
    const ImagePixels& pixels() const { return pixels_; }

private:
    double texel(int x, int y, int channel) const;
    ImagePixels pixels_;
};

class ImageLoader {
public:
    virtual ~ImageLoader() = default;
    // Returns null and sets error (naming the file) when the image cannot be read.
    virtual std::shared_ptr<const ImageSampler> load(const std::string& path, std::string& error) = 0;
};

}  // namespace relevo
