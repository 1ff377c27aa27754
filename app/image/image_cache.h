// Decoded images shared by every image loader of the process, so the preview, the node previews, a
// bake and the preset browser decode a file once. Keyed by the file's identity and version — device,
// inode, size and modification time — so a file changed on disk is decoded again at its next load,
// and hard links or symbolic links to one file share one entry. Bounded: beyond a budget of decoded
// bytes the least recently used entries are dropped (whoever still holds one keeps it alive).
// Thread-safe: the editor's render threads and its UI thread load images.
#pragma once
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/graph.h"
#include "core/image.h"

namespace relevo {

// The versions (ImageCache::fileKey) of the files the graph's image nodes read, their relative paths
// resolved against baseDir, in the nodes' order: when one changes on disk, so does this list.
std::vector<std::string> imageFileKeys(const Graph& graph, const std::string& baseDir);

class ImageCache {
public:
    explicit ImageCache(std::size_t budgetBytes);
    // The process's cache, with a budget of one material's decoded images (limits::kImageDecodedBytes).
    static ImageCache& shared();

    // "device:inode:size:mtime" of the file path names (links followed); "" when it cannot be stat'ed.
    static std::string fileKey(const std::string& path);

    // The entry for key, now the most recently used; null when there is none.
    std::shared_ptr<const ImageSampler> find(const std::string& key);
    // Stores an image (replacing an entry of the same key), then drops least recently used entries
    // until the cache is within its budget; an image larger than the budget is not kept.
    void insert(const std::string& key, std::shared_ptr<const ImageSampler> image);
    void clear();

    std::size_t bytes() const;
    std::size_t size() const;
    std::size_t budget() const { return budget_; }

private:
    struct Entry {
        std::string key;
        std::shared_ptr<const ImageSampler> image;
        std::size_t bytes;
    };
    void evictTo(std::size_t budget);  // under mutex_

    const std::size_t budget_;
    mutable std::mutex mutex_;
    std::list<Entry> order_;  // most recently used first
    std::unordered_map<std::string, std::list<Entry>::iterator> entries_;
    std::size_t bytes_ = 0;
};

}  // namespace relevo
