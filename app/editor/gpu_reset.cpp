// Recovery from a GPU reset (a lost OpenGL context): the work is autosaved first, then the window and
// its contexts are made anew with everything that held GL objects, keeping the preview's view.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <iostream>

#include "app/editor/editor_app.h"

namespace relevo::editor {

void EditorApp::recoverFromContextLoss() {
    // The work first: the document lives in memory, but a driver that reset once may do worse next.
    session_.autosaveNow();
    const PreviewPanel::ViewState view = preview_->viewState();
    int width = 0, height = 0;
    glfwGetWindowSize(window_, &width, &height);
    // Everything that holds GL objects of the lost contexts goes with them.
    thumbnails_.reset();
    const int abandoned = PreviewWorker::abandonedThreads();
    preview_.reset();
    presetBrowser_.releaseGpu();
    // A render thread left compiling (PreviewWorker::abandon) still has its context current: its
    // window stays until the process ends.
    if (PreviewWorker::abandonedThreads() > abandoned) {
        gfx_->detachImGui();
        static_cast<void>(gfx_.release());
    }
    gfx_.reset();
    window_ = nullptr;
    Result<std::unique_ptr<EditorWindow>> window = EditorWindow::create(width, height, vsync());
    if (window) {
        gfx_ = std::move(*window);
        window_ = gfx_->window();
    }
    if (!gfx_ || !attachGraphics()) {
        std::cerr << "relevo edit: the GPU reset the OpenGL context and a new one could not be made"
                  << (window ? std::string() : ": " + window.error().message) << "; the work is in the recovery file\n";
        contextLostForGood_ = true;
        quit_ = true;
        return;
    }
    preview_->restore(view);
    ++contextResets_;
    updateTitle();
    const std::string what = "the GPU reset the OpenGL context: the work was autosaved and the contexts were made anew";
    std::cerr << "relevo edit: " << what << "\n";
    log_.error(what);
}

}  // namespace relevo::editor
