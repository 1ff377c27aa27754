// The live preview: the tessellated and the POM variant of the edited graph side by side, one linked
// orbit camera (drag: rotate, wheel: zoom, right/middle drag: pan, Reset), a surface picker, height
// scale and light direction, a wireframe overlay, per viewport the GPU time (GL_TIME_ELAPSED) and the
// triangle count (GL_PRIMITIVES_GENERATED), and an optional difference view of the two variants'
// coverage and depth.
//
// Recompiles never blank the preview: a new graph's programs are compiled at most one per frame
// (tessellated, bake, POM), the old image stays on screen until all are ready, and a graph whose code
// fails keeps the last good image while its errors go to the nodes (diagnostics()). Mesa's compiles
// are synchronous, so the frame that compiles still takes as long as that one compile.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/gl/gpu_timer.h"
#include "app/gl/program.h"
#include "app/gl/render_target.h"
#include "app/image/oiio_image_loader.h"
#include "app/render/material_renderer.h"
#include "core/preset.h"

namespace relevo::editor {

class PreviewPanel {
public:
    // Needs a current GL 4.5 context. width × height is the size of each viewport.
    PreviewPanel(std::string baseDir, int width, int height);
    // Settings edits (surface, height scale, light) go through this, as undoable edits.
    std::function<void(const MaterialSettings&, const std::string& what)> editSettings;

    // Brings the images up to date (at most one program compile per call) and draws the panel.
    void draw(const Graph& graph, double nowSeconds);
    // Only the update, for callers that draw no UI (benchmarks, tests).
    void update(const Graph& graph, double nowSeconds);

    // Problems from code generation and shader compilation of the newest graph, mapped to nodes.
    const Diagnostics& diagnostics() const { return diagnostics_; }
    int renders() const { return renders_; }
    int compiles() const { return compiles_; }
    // Whether the images are final for this graph: it is shown, or it failed and the old one stays.
    bool showing(const Graph& graph) const;
    // The newest graph failed to compile (or validate); the image shows an older one.
    bool showingOlder() const { return failed_.has_value(); }
    bool hasImage() const { return lastGood_.has_value(); }

    // Viewer state (also driven by scripts).
    OrbitCamera& camera() { return camera_; }
    void resetCamera();
    void cameraChanged() { cameraMoved_ = true; }
    bool wireframe = false;
    bool difference = false;
    // Pixels of a viewport (0 tessellated, 1 POM, 2 difference), top row first, RGBA8.
    std::optional<ImagePixels> pixels(int viewport) const;
    struct Stats {
        std::optional<double> gpuMs;
        std::uint64_t triangles = 0;
    };
    const Stats& stats(int viewport) const { return stats_[viewport]; }

private:
    bool render(const Graph& graph);
    void drawViewport(int index, const char* label, float w, float h);

    OiioImageLoader images_;
    std::unique_ptr<MaterialRenderer> renderer_;
    std::optional<gl::RenderTarget> targets_[3];  // tessellated, POM, difference
    std::unique_ptr<gl::GpuTimer> timers_[2];
    Stats stats_[2];
    std::shared_ptr<gl::LinkedProgram> differenceProgram_;
    gl::VertexArray vao_;
    std::optional<Graph> rendererGraph_;  // what renderer_ holds
    std::optional<Graph> lastGood_;       // drawn in the images
    std::optional<Graph> failed_;         // newest graph, when it failed
    std::optional<Graph> shown_;          // the graph the images are final for
    Diagnostics diagnostics_, pendingDiagnostics_, goodDiagnostics_;
    OrbitCamera camera_;
    SurfaceKind framedSurface_ = SurfaceKind::Sphere;
    bool framed_ = false;
    double lastRender_ = -1e9;
    bool cameraMoved_ = false;
    bool lastWireframe_ = false, lastDifference_ = false;
    int renders_ = 0, compiles_ = 0;
};

}  // namespace relevo::editor
