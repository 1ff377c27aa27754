// The Open and Save-as file browser: a modal popup listing a folder's presets (*.json).
#pragma once
#include <optional>
#include <string>

namespace relevo::editor {

class FileBrowser {
public:
    enum class Mode { Open, SaveAs };
    struct Choice {
        Mode mode;
        std::string path;
    };

    // Shows the browser from the next frame, in the document's folder (the working directory for a
    // document without a file), its file name filled in.
    void show(Mode mode, const std::string& documentPath);
    // Once per frame; the file chosen in the frame it is chosen. The browser stays open until close()
    // (a Save as that failed keeps it open) or Cancel.
    std::optional<Choice> draw();
    void close() { closeRequested_ = true; }

private:
    Mode mode_ = Mode::Open;
    bool openRequested_ = false, closeRequested_ = false;
    std::string dir_;
    char name_[256] = {};
};

}  // namespace relevo::editor
