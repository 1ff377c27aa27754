// The live preview: the tessellated and the POM variant of the edited graph side by side, one linked
// orbit camera (drag: rotate, wheel: zoom, right/middle drag: pan, Reset), a surface picker, height
// scale and light direction, a wireframe overlay, per viewport the GPU time (GL_TIME_ELAPSED) and the
// triangle count (GL_PRIMITIVES_GENERATED), and an optional difference view of the two variants'
// coverage and depth.
//
// Rendering happens on two PreviewWorker threads, each with a context of its own: one draws every
// edit at once through the graph interpreter (no compile: a structural edit shows in the next
// frames), the other compiles the programs generated for the graph and takes over the images when
// they are linked and drawn. The frame loop goes on drawing the last finished images meanwhile, so
// neither a compile nor a slow draw stalls the editor, and a newer edit, an open or quitting never
// waits for an older compile (PreviewWorker::abandon). A graph whose code fails keeps the last good
// image while its errors go to the nodes (diagnostics()).
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/editor/preview_worker.h"
#include "core/preset.h"

namespace relevo::editor {

class PreviewPanel {
public:
    // Needs a current GL 4.5 context; width × height is the size of each viewport. bindWorkerContext
    // makes a context that shares objects with the current one current on the calling thread (true)
    // or releases it (false); without one the preview renders inline (see PreviewWorker).
    // bindCompileContext does the same for the compiling thread; without one, only the interpreter draws.
    PreviewPanel(std::string baseDir, int width, int height, std::function<bool(bool)> bindWorkerContext = {},
                 std::function<bool(bool)> bindCompileContext = {});
    ~PreviewPanel();
    PreviewPanel(const PreviewPanel&) = delete;
    PreviewPanel& operator=(const PreviewPanel&) = delete;
    // A newly opened preset's folder, for relative image paths.
    void setBaseDir(const std::string& baseDir);
    // Settings edits (surface, height scale, light) go through this, as undoable edits.
    std::function<void(const MaterialSettings&, const std::string& what)> editSettings;

    // Hands the graph to the renderer if it changed, picks up finished images and draws the panel.
    void draw(const Graph& graph);
    // Only the update, for callers that draw no UI (tests).
    void update(const Graph& graph);

    // Problems from code generation and shader compilation of the newest graph, mapped to nodes.
    const Diagnostics& diagnostics() const { return diagnostics_; }
    // Finished frames shown so far.
    int renders() const { return renders_; }
    // Whether the images are final for this graph, view and image files: it is shown, or it failed and
    // the old one stays.
    bool showing(const Graph& graph) const;
    // The newest graph failed to compile (or validate); the image shows an older one.
    bool showingOlder() const { return shown_ && shown_->failed; }
    bool hasImage() const { return shown_ && shown_->hasImage; }
    // A request is waiting for, or being drawn by, a render thread.
    bool updating() const { return worker_->busy() || deferredCompile_ || (compiler_ && compiler_->busy()); }
    // The generated programs of the newest graph are being compiled (the interpreter draws meanwhile).
    bool compiling() const;
    // What drew the shown images.
    std::optional<EvaluationPath> shownPath() const { return shown_ ? std::optional(shown_->path) : std::nullopt; }
    // Whether the shown tessellated image is the settings' mesh (not the parametric surface).
    bool showingMesh() const { return shown_ && shown_->hasImage && shown_->mesh; }
    int shownSamples() const { return shown_ && shown_->hasImage ? shown_->samples : 0; }  // the images' MSAA (1: none)
    // The meshes the surface menu's "Mesh…" offers (the shipped ones), and how a chosen file is named
    // in the preset (relative to its folder).
    std::vector<std::string> shippedMeshes;
    std::function<std::string(const std::string&)> presetPathFor;
    // A line above the viewports (what is previewed instead of the material); empty: none.
    std::string caption;
    bool threaded() const { return worker_->threaded(); }
    // The render thread, which node previews share.
    PreviewWorker& worker() { return *worker_; }
    // The versions of the image files the graph reads, as one string (for the node previews' keys).
    std::string imageFilesVersion() const;
    // The render thread's context reported a GPU reset.
    bool contextLost() const { return shown_ && shown_->contextLost; }

    // Viewer state (also driven by scripts).
    OrbitCamera& camera() { return camera_; }
    // Everything the user set up in the viewer, to carry over to a new panel (after a GPU reset).
    struct ViewState {
        PreviewView view;
        std::optional<SurfaceKind> framedFor;  // the surface the camera was framed for
    };
    ViewState viewState() const { return {view(), framed_ ? std::optional(framedSurface_) : std::nullopt}; }
    void restore(const ViewState& state);
    void resetCamera();
    bool wireframe = false;
    bool grid = true;  // the ground grid under the object
    // 4× MSAA; off by default on a software rasteriser (llvmpipe), where it doubles the preview's time.
    bool msaa = true;
    bool difference = false;
    PreviewLayout layout = PreviewLayout::SideBySide;
    // Environment light (an equirectangular .hdr/.exr; the editor sets the shipped default,
    // materials/environments/default.hdr), its strength, and the map drawn as the background.
    bool environment = true;
    double environmentStrength = 1.0;
    double environmentRotation = 0.0;  // degrees about z
    std::string environmentPath;
    std::string shippedEnvironment;  // what the map popup offers first (the editor's default map)
    bool background = false;
    // Whether the shown images are lit by the environment map, and why not when its file cannot be used.
    bool showingEnvironment() const { return shown_ && shown_->hasImage && shown_->environmentLit; }
    std::string environmentError() const { return shown_ ? shown_->environmentError : std::string(); }
    // The size the viewports were last drawn at, in the framebuffer's pixels (what is rendered), and
    // the shown images' size.
    std::array<int, 2> viewportSize() const { return viewportSize_; }
    std::optional<std::array<int, 2>> shownSize() const {
        return shown_ ? std::optional(std::array<int, 2>{shown_->width, shown_->height}) : std::nullopt;
    }
    // Pixels of a viewport (0 tessellated, 1 POM, 2 difference), top row first, RGBA8.
    std::optional<ImagePixels> pixels(int viewport) const;
    const ViewportStats& stats(int viewport) const { return stats_[viewport]; }

private:
    // The surface combo: a parametric surface, or "Mesh…" (a popup of meshes and a path field).
    void drawSurfaceChooser(MaterialSettings s);
    char meshPath_[512] = {};
    PreviewView view() const {
        return {camera_, wireframe, difference, layout, viewportSize_, grid, msaa,
                environment, environmentStrength, environmentRotation, environmentPath, environmentVersion_, background};
    }
    // The environment's controls: on/off, strength, background, and a path field.
    void drawEnvironmentControls();
    char environmentPathEdit_[512] = {};
    // Versions of files on disk (ImageCache::fileKey), looked at again when what they are the files of
    // changes, else at most twice a second (a stat per file): a file saved again reaches the preview.
    template <class Of, class Versions>
    class PolledVersions {
    public:
        template <class Look>
        const Versions& get(const Of& of, Look look) {
            const auto now = std::chrono::steady_clock::now();
            if (!(of_ && *of_ == of) || now - checkedAt_ > std::chrono::milliseconds(500)) {
                versions_ = look();
                of_ = of;
                checkedAt_ = now;
            }
            return versions_;
        }
        const Versions& last() const { return versions_; }
        void forget() { of_.reset(); }  // looked at again next time

    private:
        std::optional<Of> of_;
        Versions versions_{};
        std::chrono::steady_clock::time_point checkedAt_{};
    };
    // The graph's image files' versions.
    std::vector<std::string> imageFiles(const Graph& graph);
    PolledVersions<Graph, std::vector<std::string>> imageFiles_;
    // The environment map's file's version (environmentVersion_).
    void checkEnvironmentVersion();
    PolledVersions<std::string, std::string> environmentFile_;
    std::string environmentVersion_;
    void drawViewport(int index, const char* label, float w, float h);
    // Shows a finished frame unless the shown one is better: for the newest request where the frame
    // is not, or compiled where the frame is interpreted.
    void offer(PreviewFrame frame);

    std::array<int, 2> viewportSize_{320, 240};
    std::string baseDir_;
    std::unique_ptr<PreviewWorker> worker_;    // the interpreter's thread (and the node previews')
    std::unique_ptr<PreviewWorker> compiler_;  // the generated programs' thread; null without a context for it
    // The graph structure whose generated programs the compiler last drew: later requests of the same
    // structure (parameter edits, camera moves) draw there alone, without the interpreter.
    std::optional<Graph> compiledStructure_;
    std::optional<PreviewRequest> submitted_;
    // A new structure's request for the compiler, held until the interpreter has drawn it (update()).
    std::optional<PreviewRequest> deferredCompile_;
    std::chrono::steady_clock::time_point deferredSince_;
    static constexpr std::chrono::milliseconds kCompileDelay{250};
    std::optional<PreviewFrame> shown_;
    ViewportStats stats_[2];
    Diagnostics diagnostics_;
    OrbitCamera camera_;
    SurfaceKind framedSurface_ = SurfaceKind::Sphere;
    bool framed_ = false;
    int renders_ = 0;
};

}  // namespace relevo::editor
