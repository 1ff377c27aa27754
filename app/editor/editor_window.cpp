// GLFW windows with robust, shared OpenGL 4.5 core contexts.
#include "app/editor/editor_window.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdlib>
#include <iostream>

namespace relevo::editor {
namespace {
void contextHints() {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    // Shared contexts must agree on the reset strategy, so both ask alike. GLFW leaves it out where
    // the driver lacks the robustness extension.
    glfwWindowHint(GLFW_CONTEXT_ROBUSTNESS, GLFW_LOSE_CONTEXT_ON_RESET);
}
}  // namespace

Result<std::unique_ptr<EditorWindow>> EditorWindow::create(int width, int height, bool vsync) {
    std::unique_ptr<EditorWindow> w(new EditorWindow());
    glfwDefaultWindowHints();
    contextHints();
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // DPI-aware window size
    w->window_ = glfwCreateWindow(width, height, "Relevo", nullptr, nullptr);
    if (!w->window_) return Diagnostic::error(ErrorCode::Gpu, "cannot create a window with an OpenGL 4.5 core context");
    // RELEVO_PREVIEW_INLINE=1 skips the render window: the fallback, kept working by its test.
    const char* inlineOnly = std::getenv("RELEVO_PREVIEW_INLINE");
    if (!(inlineOnly && std::string(inlineOnly) == "1")) {
        glfwDefaultWindowHints();
        contextHints();
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        w->renderWindow_ = glfwCreateWindow(16, 16, "Relevo preview", nullptr, w->window_);
        if (w->renderWindow_) w->compileWindow_ = glfwCreateWindow(16, 16, "Relevo compiler", nullptr, w->window_);
        glfwDefaultWindowHints();
        if (!w->renderWindow_) std::cerr << "relevo edit: no shared context for the preview thread; the preview renders inline\n";
        else if (!w->compileWindow_) std::cerr << "relevo edit: no shared context for compiling; the preview stays on the graph interpreter\n";
    }
    glfwMakeContextCurrent(w->window_);
    glfwSwapInterval(vsync ? 1 : 0);
    w->robust_ = glfwGetWindowAttrib(w->window_, GLFW_CONTEXT_ROBUSTNESS) == GLFW_LOSE_CONTEXT_ON_RESET;
    return w;
}

void EditorWindow::detachImGui() {
    if (!imgui_) return;
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    imgui_ = false;
}

EditorWindow::~EditorWindow() {
    detachImGui();
    if (compileWindow_) glfwDestroyWindow(compileWindow_);
    if (renderWindow_) glfwDestroyWindow(renderWindow_);
    if (window_) glfwDestroyWindow(window_);
}

bool EditorWindow::attachImGui(const std::string& glslVersionLine) {
    if (imgui_) return true;
    if (!ImGui_ImplGlfw_InitForOpenGL(window_, true)) return false;
    if (!ImGui_ImplOpenGL3_Init(glslVersionLine.c_str())) {
        ImGui_ImplGlfw_Shutdown();
        return false;
    }
    imgui_ = true;
    return true;
}

namespace {
std::function<bool(bool)> binder(GLFWwindow* w) {
    if (!w) return {};
    return [w](bool current) {
        glfwMakeContextCurrent(current ? w : nullptr);
        return glfwGetCurrentContext() == (current ? w : nullptr);
    };
}
}  // namespace

std::function<bool(bool)> EditorWindow::renderContextBinder() const { return binder(renderWindow_); }
std::function<bool(bool)> EditorWindow::compileContextBinder() const { return binder(compileWindow_); }

bool EditorWindow::lost() {
    if (simulatedLoss_) return true;
    return robust_ && glGetGraphicsResetStatus() != GL_NO_ERROR;
}

}  // namespace relevo::editor
