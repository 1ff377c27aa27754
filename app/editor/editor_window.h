// The editor's window and its three OpenGL 4.5 contexts: the window's, which Dear ImGui draws with,
// and two hidden windows', current on the preview's render threads (the interpreter's and the
// compiler's, PreviewPanel) and sharing objects with the first.
// Both ask for robust contexts with lose-context-on-reset where the driver offers it, so a GPU reset
// shows up as lost() instead of undefined behaviour; the editor then saves the work and makes a new
// EditorWindow (the old contexts cannot be used again).
#pragma once
#include "core/result.h"
#include <functional>
#include <memory>
#include <string>

struct GLFWwindow;

namespace relevo::editor {

class EditorWindow {
public:
    // glfwInit must have run. Null with error when no OpenGL 4.5 core window can be made; a missing
    // render window only leaves renderContextBinder() empty (the preview then renders inline).
    static Result<std::unique_ptr<EditorWindow>> create(int width, int height, bool vsync);
    ~EditorWindow();
    EditorWindow(const EditorWindow&) = delete;
    EditorWindow& operator=(const EditorWindow&) = delete;

    GLFWwindow* window() const { return window_; }
    // Installs Dear ImGui's GLFW and OpenGL 3 backends on this window (an ImGui context must exist);
    // the destructor removes them.
    bool attachImGui(const std::string& glslVersionLine);
    // Removes them now (the destructor would): for a window that is left alive, unowned, while a
    // render thread still uses its context, so that another window can take Dear ImGui.
    void detachImGui();
    // Makes the render context current on the calling thread (true) or releases it (false); empty
    // when there is no render window.
    std::function<bool(bool)> renderContextBinder() const;
    // The same for the compiling render thread's context; empty when there is none.
    std::function<bool(bool)> compileContextBinder() const;

    // Whether the driver reported a reset of the window's context (which must be current), or a
    // loss was simulated. Only robust contexts report resets.
    bool lost();
    bool robust() const { return robust_; }
    // Makes the next lost() true: the scripted tests' way to drive the recovery on a driver that
    // never resets (llvmpipe).
    void simulateLoss() { simulatedLoss_ = true; }

private:
    EditorWindow() = default;

    GLFWwindow* window_ = nullptr;
    GLFWwindow* renderWindow_ = nullptr;
    GLFWwindow* compileWindow_ = nullptr;
    bool imgui_ = false;
    bool robust_ = false;
    bool simulatedLoss_ = false;
};

}  // namespace relevo::editor
