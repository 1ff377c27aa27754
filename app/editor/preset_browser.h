// File → Presets…: a window of the shipped materials as thumbnails; a click opens one.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/gl/render_target.h"

namespace relevo::editor {

class PresetBrowser {
public:
    explicit PresetBrowser(std::string materialsDir) : dir_(std::move(materialsDir)) {}
    bool visible = false;
    // Once per frame while visible (needs the UI's GL context current); the preset clicked, if any.
    std::optional<std::string> draw();
    // Drops the thumbnails (their GL objects), e.g. with a lost context.
    void releaseGpu() { presets_.clear(); }

private:
    struct Entry {
        std::string path, name;
        std::optional<gl::RenderTarget> image;
        bool tried = false;
    };
    void renderThumbnail(Entry& entry);

    std::string dir_;
    std::vector<Entry> presets_;
};

}  // namespace relevo::editor
