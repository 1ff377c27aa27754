// The preview's images: bake (the POM variant's heights), tessellated, POM, difference.
#include "app/editor/preview_renderer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/mesh/mesh_loader.h"

#include "core/environment_map.h"
#include "core/glsl_generator.h"
#include "core/render_settings.h"
#include "core/shader_library.h"
#include "core/surface.h"

namespace relevo::editor {
namespace {
constexpr int kBakeSize = 256;  // the POM variant's height map
constexpr int kPreviewSamples = 4;  // MSAA of the tessellated and POM viewports (#17 item 1)
const ProgramKind kKinds[] = {ProgramKind::Tessellated, ProgramKind::Bake, ProgramKind::Pom};

Diagnostic previewError(std::string message) { return Diagnostic::error(ErrorCode::Gpu, std::move(message)); }
}  // namespace

PreviewRenderer::PreviewRenderer(std::string baseDir, int width, int height, EvaluationPath path)
    : vao_(gl::VertexArray::create()), baseDir_(baseDir) {
    GLint maxLevel = 64;
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
    renderer_ = std::make_unique<MaterialRenderer>(&images_, std::move(baseDir), maxLevel);
    renderer_->setEvaluationPath(path);
    for (int set = 0; set < kSets; ++set) sizeTargets(set, {width, height});
    differenceProgram_ = previewProgram("programs/fullscreen.vert", "programs/preview_difference.frag", "preview difference view");
    gridProgram_ = previewProgram("programs/preview_grid.vert", "programs/preview_grid.frag", "preview ground grid");
    backgroundProgram_ = previewProgram("programs/fullscreen.vert", "programs/preview_environment.frag", "preview environment background");
}

std::shared_ptr<gl::LinkedProgram> PreviewRenderer::previewProgram(const char* vertex, const char* fragment, const std::string& what) {
    gl::ProgramSources sources;
    sources.vertex = shaderFile(vertex).value_or("");
    // Expanded like a test's stage text: the background includes lib/environment.glsl.
    Result<std::string> expanded = assembleStageText(shaderFile(fragment).value_or(""), kDefaultNoiseLookup);
    if (!expanded) {
        setupErrors_.push_back(previewError(what + ": " + expanded.error().message));
        return nullptr;
    }
    sources.fragment = std::move(*expanded);
    gl::ProgramResult made = gl::compileProgram(sources);
    if (made.ok()) return made.program;
    setupErrors_.push_back(previewError(what + ": " + made.errorText()));
    return nullptr;
}

bool PreviewRenderer::sizeTargets(int set, std::array<int, 2> size) {
    size = {std::clamp(size[0], 16, 4096), std::clamp(size[1], 16, 4096)};
    auto& targets = targets_[static_cast<std::size_t>(set)];
    if (setSize_[static_cast<std::size_t>(set)] == size && targets[0] && targets[1] && targets[2]) return true;
    for (auto& t : targets) {
        Result<gl::RenderTarget> made = gl::RenderTarget::create({size[0], size[1], {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
        if (!made) {
            setupErrors_.push_back(previewError("preview: " + made.error().message));
            return false;
        }
        t = std::move(*made);
    }
    for (auto& m : multisampled_[static_cast<std::size_t>(set)]) {
        Result<gl::MultisampleTarget> made = gl::MultisampleTarget::create(size[0], size[1], kPreviewSamples);
        m = made ? std::optional<gl::MultisampleTarget>(std::move(*made)) : std::nullopt;  // else single-sampled
    }
    setSize_[static_cast<std::size_t>(set)] = size;
    return true;
}

void PreviewRenderer::setBaseDir(std::string baseDir) {
    baseDir_ = baseDir;
    meshSetting_.reset();  // a relative mesh path may now be another file
    meshError_.reset();
    (void)renderer_->setMesh(nullptr);
    renderer_->setBaseDir(std::move(baseDir));
    rendererGraph_.reset();  // its images may now be other files
    lastGood_.reset();
}

PreviewFrame PreviewRenderer::render(const PreviewRequest& request, int set) {
    PreviewFrame frame = renderFrame(request, set);
    // Non-robust contexts always answer GL_NO_ERROR.
    frame.contextLost = glGetGraphicsResetStatus() != GL_NO_ERROR;
    return frame;
}

PreviewFrame PreviewRenderer::renderFrame(const PreviewRequest& request, int set) {
    PreviewFrame frame;
    frame.request = request;
    frame.set = set;
    frame.diagnostics = setupErrors_;
    if (set < 0 || set >= kSets || !sizeTargets(set, request.view.size)) {
        frame.failed = true;
        return frame;
    }
    frame.width = setSize_[static_cast<std::size_t>(set)][0];
    frame.height = setSize_[static_cast<std::size_t>(set)][1];
    for (int i = 0; i < 3; ++i) frame.textures[i] = targets_[set][i]->colorTexture();

    const Graph& graph = request.graph;
    if (!(rendererGraph_ && *rendererGraph_ == graph && rendererImageFiles_ == request.imageFiles)) {
        if (!renderer_->setGraph(graph, frame.diagnostics)) {  // invalid, or an unreadable image
            keepLastGood(request, set, frame);
            return frame;
        }
        rendererGraph_ = graph;
        rendererImageFiles_ = request.imageFiles;
    }
    syncMesh(graph.settings.mesh, frame.diagnostics);
    const RenderSettings settings = renderSettingsFor(graph.settings);
    frame.path = renderer_->drawnPath();
    for (ProgramKind kind : kKinds) {
        if (kind == ProgramKind::Tessellated && renderer_->mesh()) kind = ProgramKind::Mesh;
        frame.compiles += !renderer_->programCached(kind, programVariant(settings), frame.path);
        if (!renderer_->program(kind, programVariant(settings), frame.diagnostics, frame.path)) {
            keepLastGood(request, set, frame);
            return frame;
        }
    }
    if (!draw(graph, request.view, set, frame)) {
        keepLastGood(request, set, frame);
        return frame;
    }
    lastGood_ = graph;
    return frame;
}

void PreviewRenderer::keepLastGood(const PreviewRequest& request, int set, PreviewFrame& frame) {
    frame.failed = true;
    frame.hasImage = false;
    rendererGraph_.reset();
    if (!lastGood_) return;
    // The last good graph's programs are still cached, so this compiles nothing.
    Diagnostics ignored;
    if (!renderer_->setGraph(*lastGood_, ignored)) return;
    rendererGraph_ = lastGood_;
    rendererImageFiles_ = request.imageFiles;
    PreviewFrame redrawn = frame;
    if (draw(*lastGood_, request.view, set, redrawn)) {
        frame.stats = redrawn.stats;
        frame.hasImage = true;
    }
    frame.environmentLit = redrawn.environmentLit;
    frame.environmentError = redrawn.environmentError;
}

namespace {

// A file the renderer holds (the mesh, the environment map), read again when its setting changes: the
// old one goes first, an empty setting reads none, and a failure is kept to be reported every frame.
template <class Load, class Set>
void syncFile(const std::string& setting, std::optional<std::string>& held, std::optional<Diagnostic>& error, Load load, Set set) {
    if (held == setting) return;
    held = setting;
    error.reset();
    Status done = set(nullptr);
    if (!setting.empty()) {
        auto loaded = load();
        if (loaded) done = set(std::move(*loaded));
        else done = std::move(loaded).error();
    }
    if (!done) error = std::move(done).error();
}

}  // namespace

void PreviewRenderer::syncMesh(const std::string& mesh, Diagnostics& diagnostics) {
    syncFile(mesh, meshSetting_, meshError_, [&] { return loadMeshShared(mesh, baseDir_); },
             [&](std::shared_ptr<const TriangleMesh> m) { return renderer_->setMesh(std::move(m)); });
    if (meshError_) diagnostics.push_back(*meshError_);
}

EnvironmentLighting PreviewRenderer::syncEnvironment(const PreviewView& view, PreviewFrame& frame) {
    const std::string path = view.environment ? view.environmentPath : std::string();
    // The file's version is part of the setting: a map saved again is read again.
    syncFile(path.empty() ? path : path + "\n" + view.environmentVersion, environmentSetting_, environmentError_,
             [&] { return loadEnvironmentMap(images_, path); },
             [&](std::shared_ptr<const EnvironmentMap> m) { return renderer_->setEnvironment(std::move(m)); });
    if (environmentError_) {
        frame.diagnostics.push_back(*environmentError_);
        frame.environmentError = environmentError_->message;
    }
    const EnvironmentMap* map = renderer_->environment();
    if (!view.environment || !map) return {};
    frame.environmentLit = true;
    EnvironmentLighting lighting = environmentLighting(*map, std::max(view.environmentStrength, 0.0));
    lighting.rotationDegrees = view.environmentRotation;
    return lighting;
}

void PreviewRenderer::drawBackground(const OrbitCamera& camera, double aspect, const std::array<int, 2>& size, const EnvironmentLighting& lighting) {
    if (!backgroundProgram_) return;
    backgroundProgram_->set("u_inverseViewProjection", glm::inverse(camera.viewProjection(aspect)));
    backgroundProgram_->set("u_viewportSize", glm::vec2(size[0], size[1]));
    backgroundProgram_->set("u_environmentStrength", static_cast<float>(lighting.strength));
    const double turn = glm::radians(lighting.rotationDegrees);
    backgroundProgram_->set("u_environmentRotation", glm::vec2(std::cos(turn), std::sin(turn)));
    backgroundProgram_->set("u_environmentMap", kEnvironmentMapUnit);
    glBindTextureUnit(kEnvironmentMapUnit, renderer_->environmentTexture());
    backgroundProgram_->use();
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
}

void PreviewRenderer::drawGrid(const RenderSettings& settings, const OrbitCamera& camera, double aspect) {
    if (!gridProgram_) return;
    // Just below the lowest point the relief can reach (the guaranteed bounds), as wide as the camera sees.
    const DisplacementBounds& b = renderer_->mesh() ? renderer_->meshDisplacementBounds() : renderer_->displacementBounds(settings.surface, settings.shape);
    const double relief = settings.heightScale * std::max(std::abs(b.height[0]), std::abs(b.height[1]));
    const double extent = renderer_->mesh() ? 1.0 : surfaceMaxExtent(settings.surface, settings.shape);
    const double below = settings.surface == SurfaceKind::Plane && !renderer_->mesh() ? relief : extent + relief;
    gridProgram_->set("u_viewProjection", camera.viewProjection(aspect));
    gridProgram_->set("u_height", static_cast<float>(-(std::isfinite(below) ? below : extent) - 0.02));
    gridProgram_->set("u_extent", static_cast<float>(std::max(camera.distance * 3.0, 4.0)));
    gridProgram_->set("u_spacing", 0.25f);
    gridProgram_->use();
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // the target's alpha stays
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

bool PreviewRenderer::draw(const Graph& graph, const PreviewView& view, int set, PreviewFrame& frame) {
    GLint previousFramebuffer = 0;
    GLint viewport[4];
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFramebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
    RenderSettings settings = renderSettingsFor(graph.settings);
    settings.environment = syncEnvironment(view, frame);
    Diagnostics diagnostics;
    bool ok = true;
    // POM's heights (and the height range) come from the bake; its normals only in the normal-map mode.
    if (auto maps = renderer_->bake(kBakeSize, settings, diagnostics, !MaterialRenderer::heightsSuffice(settings)))
        settings.heightRange = {maps->hmin, maps->hmax};
    else ok = false;
    const double aspect = double(frame.width) / frame.height;
    // With a mesh the tessellated view draws it; POM draws only the parametric surfaces.
    const ProgramKind variants[2] = {renderer_->mesh() ? ProgramKind::Mesh : ProgramKind::Tessellated, ProgramKind::Pom};
    frame.mesh = renderer_->mesh() != nullptr;
    // A variant not shown is not drawn (the difference view needs both).
    const bool drawn[2] = {view.difference || view.layout != PreviewLayout::Pom, view.difference || view.layout != PreviewLayout::Tessellated};
    gl::GpuTimer timers[2];
    gl::PipelineStatistics counts[2];
    for (int i = 0; i < 2 && ok; ++i) {
        if (!drawn[i]) continue;
        gl::RenderTarget& t = *targets_[set][i];
        const gl::MultisampleTarget* ms = view.msaa && multisampled_[set][i] ? &*multisampled_[set][i] : nullptr;
        // Bound before the timer starts: see GpuTimer's llvmpipe note.
        if (ms) ms->bind(), ms->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f));
        else t.bind(), t.clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f));
        if (view.background && settings.environment.enabled) drawBackground(view.camera, aspect, {frame.width, frame.height}, settings.environment);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        timers[i].begin();
        counts[i].begin();
        ok = renderer_->draw(variants[i], settings, view.camera, aspect, diagnostics) && ok;
        counts[i].end();
        timers[i].end();
        if (view.grid && ok) drawGrid(settings, view.camera, aspect);
        if (view.wireframe && ok) {
            // Edges over the shaded surface, coloured by the normal shading so they stand out.
            RenderSettings lines = settings;
            lines.shading = Shading::Normals;
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glEnable(GL_POLYGON_OFFSET_LINE);
            glPolygonOffset(-1.0f, -1.0f);
            glDepthFunc(GL_LEQUAL);
            renderer_->draw(variants[i], lines, view.camera, aspect, diagnostics);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glDisable(GL_POLYGON_OFFSET_LINE);
            glDepthFunc(GL_LESS);
        }
        glDisable(GL_DEPTH_TEST);
        if (ms) ms->resolveInto(t);
        frame.samples = ms ? ms->samples() : 1;
    }
    if (ok && view.difference && differenceProgram_) {
        targets_[set][2]->bind();
        const OrbitCamera& camera = view.camera;
        const float nearPlane = static_cast<float>(std::max(camera.distance * 0.01, 1e-3));
        const float farPlane = static_cast<float>(camera.distance * 10.0 + 10.0);
        differenceProgram_->set("u_depthTess", 0);
        differenceProgram_->set("u_depthPom", 1);
        differenceProgram_->set("u_nearFar", glm::vec2(nearPlane, farPlane));
        differenceProgram_->set("u_depthRange", static_cast<float>(std::max(0.02 * settings.heightScale, 1e-3)));
        glBindTextureUnit(0, targets_[set][0]->depthTexture());
        glBindTextureUnit(1, targets_[set][1]->depthTexture());
        differenceProgram_->use();
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    // Wait here, on the render thread, so the images are complete before they are handed to the
    // display and the query results can be read without another round trip.
    glFinish();
    for (int i = 0; i < 2; ++i) {
        if (!drawn[i]) continue;
        frame.stats[i].gpuMs = timers[i].latestMilliseconds();
        if (auto c = counts[i].result()) frame.stats[i].triangles = c->primitivesGenerated;
    }
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error) frame.diagnostics.push_back(d);
    frame.hasImage = ok;
    return ok;
}

}  // namespace relevo::editor
