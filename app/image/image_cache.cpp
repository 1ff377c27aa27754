// The process-wide cache of decoded images.
#include "app/image/image_cache.h"

#include <sys/stat.h>

#include "core/eval.h"
#include "core/limits.h"
#include "core/material_images.h"

namespace relevo {

std::vector<std::string> imageFileKeys(const Graph& graph, const std::string& baseDir) {
    std::vector<std::string> keys;
    for (NodeId id : imageNodes(graph)) {
        const std::string& path = graph.param(*graph.findNode(id), "path").text;
        keys.push_back(path.empty() ? std::string() : ImageCache::fileKey(resolvePath(baseDir, path)));
    }
    return keys;
}

ImageCache::ImageCache(std::size_t budgetBytes) : budget_(budgetBytes) {}

ImageCache& ImageCache::shared() {
    static ImageCache cache(limits::kImageDecodedBytes);
    return cache;
}

std::string ImageCache::fileKey(const std::string& path) {
    struct ::stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    const long long mtimeNs = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
    return std::to_string(static_cast<unsigned long long>(st.st_dev)) + ":" + std::to_string(static_cast<unsigned long long>(st.st_ino)) +
           ":" + std::to_string(static_cast<long long>(st.st_size)) + ":" + std::to_string(mtimeNs);
}

std::shared_ptr<const ImageSampler> ImageCache::find(const std::string& key) {
    std::lock_guard lock(mutex_);
    auto it = entries_.find(key);
    if (it == entries_.end()) return nullptr;
    order_.splice(order_.begin(), order_, it->second);
    return it->second->image;
}

void ImageCache::insert(const std::string& key, std::shared_ptr<const ImageSampler> image) {
    if (!image) return;
    const ImagePixels& p = image->pixels();
    const std::size_t bytes = p.data.size() * sizeof(float);
    std::lock_guard lock(mutex_);
    if (auto it = entries_.find(key); it != entries_.end()) {
        bytes_ -= it->second->bytes;
        order_.erase(it->second);
        entries_.erase(it);
    }
    if (bytes > budget_) return;
    evictTo(budget_ - bytes);
    order_.push_front({key, std::move(image), bytes});
    entries_[key] = order_.begin();
    bytes_ += bytes;
}

void ImageCache::evictTo(std::size_t budget) {
    while (bytes_ > budget && !order_.empty()) {
        bytes_ -= order_.back().bytes;
        entries_.erase(order_.back().key);
        order_.pop_back();
    }
}

void ImageCache::clear() {
    std::lock_guard lock(mutex_);
    order_.clear();
    entries_.clear();
    bytes_ = 0;
}

std::size_t ImageCache::bytes() const {
    std::lock_guard lock(mutex_);
    return bytes_;
}

std::size_t ImageCache::size() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
}

}  // namespace relevo
