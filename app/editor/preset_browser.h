// File → Presets…: a window of the shipped materials as thumbnails; a click opens one. The thumbnails
// render on the preview's render thread (a compile each on llvmpipe), one at a time, so the UI never
// waits for them.
#pragma once
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/editor/preview_worker.h"
#include "app/gl/objects.h"

namespace relevo::editor {

class PresetBrowser {
public:
    explicit PresetBrowser(std::string materialsDir) : dir_(std::move(materialsDir)) {}
    bool visible = false;
    // Once per frame while visible, on the UI thread; renders go to worker. The preset clicked, if any.
    std::optional<std::string> draw(PreviewWorker& worker);
    // Thumbnails drawn and shown so far.
    int thumbnails() const;
    // Drops the thumbnails (their GL objects), e.g. with a lost context.
    void releaseGpu() { presets_.clear(); }

    // A preset's thumbnail as RGBA8 pixels, top row first; empty when it cannot be drawn. Needs a
    // current GL context (the render thread's).
    static std::vector<std::uint8_t> renderThumbnail(const std::string& presetPath);

private:
    struct Render {
        std::atomic<bool> done{false};
        std::vector<std::uint8_t> rgba;  // written by the render thread before done
    };
    struct Entry {
        std::string path, name;
        gl::Texture texture;
        std::shared_ptr<Render> render;  // in flight or finished, not yet uploaded
        bool tried = false;
    };

    std::string dir_;
    std::vector<Entry> presets_;
};

}  // namespace relevo::editor
