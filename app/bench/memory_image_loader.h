// An ImageLoader over pixels held in memory: lets a graph's image_height node read a bake's height
// map without an image library (the render-only build has none).
#pragma once
#include <map>
#include <memory>
#include <string>

#include "core/image.h"

namespace relevo::bench {

class MemoryImageLoader : public ImageLoader {
public:
    // Registers pixels under a path (use an absolute, made-up path such as /relevo-bench/tiles/sphere).
    void put(const std::string& path, ImagePixels pixels) {
        images_[path] = std::make_shared<const ImageSampler>(std::move(pixels));
    }
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override {
        auto it = images_.find(path);
        if (it != images_.end()) return it->second;
        return Diagnostic::error(ErrorCode::Image, "no in-memory image '" + path + "'");
    }

private:
    std::map<std::string, std::shared_ptr<const ImageSampler>> images_;
};

}  // namespace relevo::bench
