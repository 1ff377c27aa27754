// The editor's entry point: a GLFW window with Dear ImGui panels (node canvas, inspector, preview,
// diagnostics log) on one preset, optionally driven by a script and saved as a screenshot.
#pragma once
#include <optional>
#include <string>

#include "app/editor/script/script.h"

namespace relevo::editor {

struct EditorOptions {
    std::string presetPath;
    std::optional<Script> script;
    std::string screenshotPath;  // save the window after the last frame, then exit
    int frames = 3;              // with a screenshot and no script: frames to render first
    std::string saveTo;          // save the preset here before exiting (script / screenshot runs)
    std::string materialsDir;    // the preset browser's folder (the source tree's materials/)
};

// Runs the editor until the window closes (or the script / screenshot is done). Returns the process
// exit code: 0, or 1 when the preset, the window or a script action failed (the reason is printed).
int runEditor(const EditorOptions& options);

// Where the window layout (Dear ImGui's ini file) lives: $XDG_CONFIG_HOME/relevo or ~/.config/relevo.
std::string layoutFilePath();

}  // namespace relevo::editor
