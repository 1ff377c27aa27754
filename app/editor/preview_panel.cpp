// The preview panel: tessellated and POM variants, rendered offscreen when something changed.
#include "app/editor/preview_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/render_settings.h"
#include "core/shader_library.h"
#include "core/surface.h"

namespace relevo::editor {
namespace {
constexpr double kMinSecondsBetweenRenders = 0.05;  // while edits stream in (slider drags)
constexpr int kBakeSize = 256;                      // the POM variant's height map
const ProgramKind kKinds[] = {ProgramKind::Tessellated, ProgramKind::Bake, ProgramKind::Pom};
const char* kSurfaceNames[] = {"sphere", "cylinder", "torus", "plane"};
}  // namespace

PreviewPanel::PreviewPanel(std::string baseDir, int width, int height) : vao_(gl::VertexArray::create()) {
    GLint maxLevel = 64;
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
    renderer_ = std::make_unique<MaterialRenderer>(&images_, std::move(baseDir), maxLevel);
    std::string error;
    for (auto& t : targets_) {
        t = gl::RenderTarget::create({width, height, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24}, &error);
        if (!t) diagnostics_.push_back({Severity::Error, "preview: " + error, {}, {}, -1, 0, 0});
    }
    for (auto& t : timers_) t = std::make_unique<gl::GpuTimer>();
    gl::ProgramSources sources;
    sources.vertex = shaderFile("programs/fullscreen.vert").value_or("");
    sources.fragment = shaderFile("programs/preview_difference.frag").value_or("");
    gl::ProgramResult diff = gl::compileProgram(sources);
    if (diff.ok()) differenceProgram_ = diff.program;
    else diagnostics_.push_back({Severity::Error, "preview difference view: " + diff.errorText(), {}, {}, -1, 0, 0});
}

void PreviewPanel::resetCamera() {
    camera_ = OrbitCamera{};
    framed_ = false;
    cameraMoved_ = true;
}

bool PreviewPanel::showing(const Graph& graph) const {
    if (!targets_[0]) return true;
    if (cameraMoved_ || wireframe != lastWireframe_ || difference != lastDifference_) return false;
    return (shown_ && *shown_ == graph) || (failed_ && *failed_ == graph);
}

void PreviewPanel::update(const Graph& graph, double nowSeconds) {
    if (!targets_[0] || !targets_[1] || !targets_[2]) return;
    const bool viewChanged = cameraMoved_ || wireframe != lastWireframe_ || difference != lastDifference_;
    if (shown_ && *shown_ == graph && !viewChanged) {
        if (failed_) {  // back to the shown graph (an undo of a broken edit)
            failed_.reset();
            diagnostics_ = goodDiagnostics_;
        }
        return;
    }
    if (failed_ && *failed_ == graph) {
        // Keep the last good image; a camera move redraws it with the last good programs.
        if (viewChanged && lastGood_) {
            Diagnostics ignored;
            if (!(rendererGraph_ && *rendererGraph_ == *lastGood_) && renderer_->setGraph(*lastGood_, ignored)) rendererGraph_ = lastGood_;
            render(*lastGood_);
        }
        return;
    }
    if (nowSeconds - lastRender_ < kMinSecondsBetweenRenders && !(shown_ && *shown_ == graph)) return;
    if (!(rendererGraph_ && *rendererGraph_ == graph)) {
        pendingDiagnostics_.clear();
        if (!renderer_->setGraph(graph, pendingDiagnostics_)) {
            // Invalid or an unreadable image: keep the old image and programs.
            failed_ = graph;
            diagnostics_ = pendingDiagnostics_;
            if (lastGood_) renderer_->setGraph(*lastGood_, pendingDiagnostics_);
            rendererGraph_ = lastGood_;
            return;
        }
        rendererGraph_ = graph;
    }
    // At most one compile per frame; the old image stays until every program is ready.
    const RenderSettings settings = renderSettingsFor(graph.settings);
    for (ProgramKind kind : kKinds) {
        if (renderer_->programCached(kind, settings.spacing)) {
            if (!renderer_->program(kind, settings.spacing, pendingDiagnostics_)) {
                failed_ = graph;
                diagnostics_ = pendingDiagnostics_;
                return;
            }
            continue;
        }
        ++compiles_;
        if (!renderer_->program(kind, settings.spacing, pendingDiagnostics_)) {
            failed_ = graph;
            diagnostics_ = pendingDiagnostics_;
            // Back to the last good graph, whose programs are cached, for camera moves.
            Diagnostics ignored;
            if (lastGood_ && renderer_->setGraph(*lastGood_, ignored)) rendererGraph_ = lastGood_;
            else rendererGraph_.reset();
            return;
        }
        return;  // next frame goes on
    }
    diagnostics_ = pendingDiagnostics_;
    if (render(graph)) {
        failed_.reset();
        lastGood_ = graph;
        shown_ = graph;
        goodDiagnostics_ = diagnostics_;
        lastRender_ = nowSeconds;
    }
}

bool PreviewPanel::render(const Graph& graph) {
    GLint previousFramebuffer = 0;
    GLint viewport[4];
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFramebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
    RenderSettings settings = renderSettingsFor(graph.settings);
    if (!framed_ || framedSurface_ != settings.surface) {
        camera_.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) * 1.1, camera_.fovYDegrees, 0.85);
        framed_ = true;
        framedSurface_ = settings.surface;
    }
    Diagnostics diagnostics;
    bool ok = true;
    if (auto maps = renderer_->bake(kBakeSize, settings, diagnostics)) settings.heightRange = {maps->hmin, maps->hmax};
    else ok = false;
    const double aspect = double(targets_[0]->width()) / targets_[0]->height();
    const ProgramKind variants[2] = {ProgramKind::Tessellated, ProgramKind::Pom};
    for (int i = 0; i < 2 && ok; ++i) {
        gl::RenderTarget& t = *targets_[i];
        t.bind();
        t.clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f));
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        timers_[i]->begin();
        auto counts = gl::PipelineStatistics::measure(
            [&] { ok = renderer_->draw(variants[i], settings, camera_, aspect, diagnostics) && ok; });
        timers_[i]->end();
        if (counts) stats_[i].triangles = counts->primitivesGenerated;
        if (wireframe && ok) {
            // Edges over the shaded surface, coloured by the normal shading so they stand out.
            RenderSettings lines = settings;
            lines.shading = Shading::Normals;
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glEnable(GL_POLYGON_OFFSET_LINE);
            glPolygonOffset(-1.0f, -1.0f);
            glDepthFunc(GL_LEQUAL);
            renderer_->draw(variants[i], lines, camera_, aspect, diagnostics);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glDisable(GL_POLYGON_OFFSET_LINE);
            glDepthFunc(GL_LESS);
        }
        glDisable(GL_DEPTH_TEST);
    }
    if (ok && difference && differenceProgram_) {
        gl::RenderTarget& t = *targets_[2];
        t.bind();
        const float nearPlane = static_cast<float>(std::max(camera_.distance * 0.01, 1e-3));
        const float farPlane = static_cast<float>(camera_.distance * 10.0 + 10.0);
        differenceProgram_->set("u_depthTess", 0);
        differenceProgram_->set("u_depthPom", 1);
        differenceProgram_->set("u_nearFar", glm::vec2(nearPlane, farPlane));
        differenceProgram_->set("u_depthRange", static_cast<float>(std::max(0.02 * settings.heightScale, 1e-3)));
        glBindTextureUnit(0, targets_[0]->depthTexture());
        glBindTextureUnit(1, targets_[1]->depthTexture());
        differenceProgram_->use();
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error) diagnostics_.push_back(d);
    cameraMoved_ = false;
    lastWireframe_ = wireframe;
    lastDifference_ = difference;
    ++renders_;
    return ok;
}

std::optional<ImagePixels> PreviewPanel::pixels(int viewport) const {
    if (viewport < 0 || viewport > 2 || !targets_[viewport]) return std::nullopt;
    const std::vector<std::uint8_t> rgba = targets_[viewport]->readPixelsRGBA8();
    ImagePixels image{targets_[viewport]->width(), targets_[viewport]->height(), 4, std::vector<float>(rgba.size())};
    for (std::size_t i = 0; i < rgba.size(); ++i) image.data[i] = rgba[i] / 255.0f;
    return image;
}

void PreviewPanel::drawViewport(int index, const char* label, float w, float h) {
    ImGui::BeginGroup();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    // GL's rows are bottom-up: flip v.
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(targets_[index]->colorTexture())), {w, h}, {0, 1}, {1, 0});
    ImGui::SetCursorScreenPos(at);
    ImGui::PushID(index);
    ImGui::InvisibleButton("##orbit", {w, h}, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive()) {
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
            camera_.azimuthDegrees -= double(io.MouseDelta.x) * 0.5;
            camera_.elevationDegrees = std::clamp(camera_.elevationDegrees + double(io.MouseDelta.y) * 0.5, -89.0, 89.0);
            cameraMoved_ = true;
        } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
            // Pan in the view plane, scaled so the point under the cursor follows it.
            const glm::mat4 view = camera_.view();
            const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
            const float scale = static_cast<float>(2.0 * camera_.distance * std::tan(glm::radians(camera_.fovYDegrees) * 0.5) / h);
            camera_.target += (-io.MouseDelta.x * right + io.MouseDelta.y * up) * scale;
            cameraMoved_ = true;
        }
    }
    if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
        camera_.distance = std::clamp(camera_.distance * std::pow(0.9, double(io.MouseWheel)), 0.2, 200.0);
        cameraMoved_ = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: drag to rotate, right/middle drag to pan, wheel to zoom", label);
    ImGui::PopID();
    if (index < 2) {
        const Stats& s = stats_[index];
        if (s.gpuMs) ImGui::Text("%s  %.2f ms GPU  %llu tris", label, *s.gpuMs, static_cast<unsigned long long>(s.triangles));
        else ImGui::Text("%s  — ms GPU  %llu tris", label, static_cast<unsigned long long>(s.triangles));
    } else ImGui::TextUnformatted("difference: red tess only, blue POM only, heat = depth");
    ImGui::EndGroup();
}

void PreviewPanel::draw(const Graph& graph, double nowSeconds) {
    if (!targets_[0] || !targets_[1] || !targets_[2]) {
        for (const Diagnostic& d : diagnostics_) ImGui::TextColored({1, 0.4f, 0.3f, 1}, "%s", d.message.c_str());
        return;
    }
    update(graph, nowSeconds);
    for (int i = 0; i < 2; ++i)
        if (auto ms = timers_[i]->latestMilliseconds()) stats_[i].gpuMs = ms;

    // Controls: surface, height scale, light, wireframe, difference, reset.
    MaterialSettings s = graph.settings;
    int surface = static_cast<int>(s.surface);
    ImGui::SetNextItemWidth(110);
    if (ImGui::Combo("surface", &surface, kSurfaceNames, 4) && editSettings) {
        s.surface = static_cast<SurfaceKind>(surface);
        editSettings(s, "surface");
    }
    ImGui::SameLine();
    float height = static_cast<float>(s.heightScale);
    ImGui::SetNextItemWidth(110);
    if (ImGui::DragFloat("height", &height, 0.01f, 0.0f, 10.0f, "%.3f") && editSettings) {
        s.heightScale = height;
        editSettings(s, "height_scale");
    }
    ImGui::SameLine();
    float light[3] = {static_cast<float>(s.lightDirection[0]), static_cast<float>(s.lightDirection[1]), static_cast<float>(s.lightDirection[2])};
    ImGui::SetNextItemWidth(170);
    if (ImGui::DragFloat3("light", light, 0.01f, -1.0f, 1.0f, "%.2f") && editSettings) {
        s.lightDirection = {light[0], light[1], light[2]};
        editSettings(s, "light_direction");
    }
    ImGui::Checkbox("wireframe", &wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("difference", &difference);
    ImGui::SameLine();
    if (ImGui::Button("Reset camera")) resetCamera();

    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float aspect = float(targets_[0]->width()) / float(targets_[0]->height());
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const int columns = difference ? 3 : 2;
    float w = std::max((avail.x - spacing * float(columns - 1)) / float(columns), 16.0f), h = w / aspect;
    const float textRows = ImGui::GetTextLineHeightWithSpacing() * 2;
    if (h > avail.y - textRows && avail.y > 40) {
        h = avail.y - textRows;
        w = h * aspect;
    }
    drawViewport(0, "tessellated", w, h);
    ImGui::SameLine();
    drawViewport(1, "POM", w, h);
    if (difference) {
        ImGui::SameLine();
        drawViewport(2, "difference", w, h);
    }
    int errors = 0;
    for (const Diagnostic& d : diagnostics_) errors += d.severity == Severity::Error;
    if (failed_) ImGui::TextColored({1, 0.4f, 0.3f, 1}, "%d problem(s): showing the last good version (see the nodes)", errors);
    else if (!(shown_ && *shown_ == graph)) ImGui::TextDisabled("compiling…");
    else ImGui::TextDisabled("%d×%d each", targets_[0]->width(), targets_[0]->height());
}

}  // namespace relevo::editor
