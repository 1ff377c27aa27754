// What the live preview draws, without the UI or any thread: the tessellated and the POM variant of
// a graph (and their difference view), multisampled and over a ground grid, into one of three sets
// of offscreen images. It runs where its GL context is current: on the preview's worker thread
// (PreviewWorker), or inline as a fallback.
//
// A graph that fails (invalid, an unreadable image, a compile or link error) keeps the last good
// graph on the images, drawn with the asked-for view, and reports the failure's diagnostics mapped
// to nodes; so an error never blanks the preview.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "app/gl/gpu_timer.h"
#include "app/gl/multisample_target.h"
#include "app/gl/program.h"
#include "app/gl/render_target.h"
#include "app/image/oiio_image_loader.h"
#include "app/render/material_renderer.h"

namespace relevo::editor {

// Everything besides the graph that changes the preview's images.
// Which viewports the preview shows: both variants side by side, or one of them large.
enum class PreviewLayout { SideBySide, Tessellated, Pom };

struct PreviewView {
    OrbitCamera camera;
    bool wireframe = false;
    bool difference = false;
    PreviewLayout layout = PreviewLayout::SideBySide;
    std::array<int, 2> size{320, 240};  // pixels of each viewport: the panel's, as it is drawn
    bool grid = true;                   // a ground grid under the object
    bool msaa = true;                   // multisampled tessellated and POM images (where the driver has it)
    // Image-based light from an equirectangular .hdr/.exr map (core/environment_map.h) besides the
    // directional light, and optionally the map as the background. An empty path: none.
    bool environment = false;
    double environmentStrength = 1.0;
    double environmentRotation = 0.0;  // degrees about z, counter-clockwise seen from above
    std::string environmentPath;
    std::string environmentVersion;  // ImageCache::fileKey of the map: a file changed on disk is read again
    bool background = false;
    bool operator==(const PreviewView&) const = default;
};

struct PreviewRequest {
    Graph graph;
    PreviewView view;
    // The versions of the image files the graph reads (imageFileKeys): a file changed on disk makes
    // a new request, which loads it again.
    std::vector<std::string> imageFiles;
    bool operator==(const PreviewRequest&) const = default;
};

struct ViewportStats {
    std::optional<double> gpuMs;  // GL_TIME_ELAPSED of the variant's draw
    std::uint64_t triangles = 0;  // GL_PRIMITIVES_GENERATED
};

// One finished render: what was asked, what the images show and the textures that hold them.
struct PreviewFrame {
    PreviewRequest request;
    bool failed = false;    // request.graph failed: the images show the last good graph, if any
    bool hasImage = false;  // the textures hold a drawn image
    Diagnostics diagnostics;
    std::array<ViewportStats, 2> stats;  // tessellated, POM
    int set = -1;                        // which image set (0..2) holds it
    std::array<unsigned, 3> textures{};  // RGBA8 colour: tessellated, POM, difference
    int width = 0, height = 0;
    int compiles = 0;                    // programs compiled for this frame
    EvaluationPath path = EvaluationPath::Specialised;  // what drew the images
    bool mesh = false;                   // the tessellated image shows the settings' mesh, not the surface
    int samples = 1;                     // multisampling of the tessellated and POM images (1: none)
    bool contextLost = false;            // the render context reported a GPU reset
    bool environmentLit = false;         // the images are lit by request.view's environment map
    std::string environmentError;        // why it is not, when its file cannot be used ("" otherwise)
};

class PreviewRenderer {
public:
    static constexpr int kSets = 3;  // shown, finished-not-yet-shown, being drawn
    // Needs a current GL 4.5 context; width × height is the size of each viewport image. path: the
    // graph interpreter (every graph draws at once) or the programs generated for each graph.
    PreviewRenderer(std::string baseDir, int width, int height, EvaluationPath path);
    // A newly opened preset's folder, for relative image paths.
    void setBaseDir(std::string baseDir);

    // Draws request into image set `set` (0..kSets-1) and returns the frame; the GPU may still be
    // working on it (fence it before another context samples the images).
    PreviewFrame render(const PreviewRequest& request, int set);

private:
    PreviewFrame renderFrame(const PreviewRequest& request, int set);
    bool draw(const Graph& graph, const PreviewView& view, int set, PreviewFrame& frame);
    void keepLastGood(const PreviewRequest& request, int set, PreviewFrame& frame);

    // Loads the settings' mesh (relative to the preset's folder) when it changed; a mesh that cannot
    // be read is an error in diagnostics (every frame, until the setting changes) and the surface
    // is drawn instead.
    void syncMesh(const std::string& mesh, Diagnostics& diagnostics);
    // Loads the view's environment map when its path changed; a file that cannot be used is an error
    // in diagnostics and frame.environmentError (every frame, until the path changes) and the images
    // are lit by the directional light alone. The lighting to draw with (disabled when off or failed).
    EnvironmentLighting syncEnvironment(const PreviewView& view, PreviewFrame& frame);
    // The environment map behind the object, into the bound target (before the object: no depth).
    void drawBackground(const OrbitCamera& camera, double aspect, const std::array<int, 2>& size, const EnvironmentLighting& lighting);
    // Makes set's images size[0] × size[1] (a resized panel); false when they cannot be made.
    bool sizeTargets(int set, std::array<int, 2> size);
    // The ground grid under the drawn object (surface or mesh), into the bound target: depth-tested
    // against the object, not written, so the difference view compares the objects alone.
    void drawGrid(const RenderSettings& settings, const OrbitCamera& camera, double aspect);
    // One of the preview's own programs (difference view, grid); null with a setup error when it fails.
    std::shared_ptr<gl::LinkedProgram> previewProgram(const char* vertex, const char* fragment, const std::string& what);

    std::array<std::array<int, 2>, kSets> setSize_{};  // each set's images' size
    OiioImageLoader images_;
    std::unique_ptr<MaterialRenderer> renderer_;
    std::array<std::array<std::optional<gl::RenderTarget>, 3>, kSets> targets_;  // [set][tess, POM, difference]
    // The tessellated and POM viewports are drawn with kPreviewSamples-fold multisampling into these and
    // resolved into targets_ (none where the driver has no multisampling: drawn into targets_ directly).
    std::array<std::array<std::optional<gl::MultisampleTarget>, 2>, kSets> multisampled_;
    std::shared_ptr<gl::LinkedProgram> differenceProgram_;
    std::shared_ptr<gl::LinkedProgram> gridProgram_;  // programs/preview_grid.*
    std::shared_ptr<gl::LinkedProgram> backgroundProgram_;  // programs/preview_environment.frag
    gl::VertexArray vao_;
    Diagnostics setupErrors_;
    std::optional<Graph> rendererGraph_;  // what renderer_ holds
    std::vector<std::string> rendererImageFiles_;  // the versions of its images
    std::optional<Graph> lastGood_;
    std::string baseDir_;
    std::optional<std::string> meshSetting_;  // the setting the renderer's mesh (or meshError_) is for
    std::optional<Diagnostic> meshError_;
    std::optional<std::string> environmentSetting_;  // the path and version the renderer's map (or environmentError_) is for
    std::optional<Diagnostic> environmentError_;
};

}  // namespace relevo::editor
