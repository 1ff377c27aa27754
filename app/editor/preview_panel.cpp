// The preview panel: tessellated and POM variants, rendered offscreen when something changed.
#include "app/editor/preview_panel.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>
#include <glm/gtc/matrix_transform.hpp>

#include "app/image/image_cache.h"
#include "core/render_settings.h"
#include "core/settings_table.h"
#include "core/surface.h"

namespace relevo::editor {
namespace {

// What the generated programs depend on: the nodes, their types and links, and the settings but
// for those that are only uniforms (parameter values, height scale, light).
Graph structureOf(const Graph& graph) {
    Graph s = graph;
    for (Node& n : s.nodes)
        for (auto& [name, value] : n.params)
            if (value.type != ParamType::String) value.number = {0.0, 0.0, 0.0};
    s.settings.heightScale = 0.0;
    s.settings.lightDirection = {0.0, 0.0, 0.0};
    return s;
}
}  // namespace

PreviewPanel::PreviewPanel(std::string baseDir, int width, int height, std::function<bool(bool)> bindWorkerContext,
                           std::function<bool(bool)> bindCompileContext)
    : baseDir_(baseDir), worker_(std::make_unique<PreviewWorker>(std::move(bindWorkerContext), baseDir, width, height, EvaluationPath::Interpreted)) {
    if (bindCompileContext)
        compiler_ = std::make_unique<PreviewWorker>(std::move(bindCompileContext), std::move(baseDir), width, height,
                                                    EvaluationPath::Specialised, false);
    // Measured on llvmpipe (2 cores): marble's first preview 1.4 s single-sampled, 3.0 s with 4× MSAA.
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    msaa = !(renderer && std::string(renderer).find("llvmpipe") != std::string::npos);
}

PreviewPanel::~PreviewPanel() {
    // A compile in flight is not waited for: its thread finishes alone (see PreviewWorker::abandon).
    for (std::unique_ptr<PreviewWorker>* w : {&compiler_, &worker_})
        if (*w && (*w)->threaded() && (*w)->busy()) {
            (*w)->abandon();
            static_cast<void>(w->release());
        }
}

std::vector<std::string> PreviewPanel::imageFiles(const Graph& graph) {
    return imageFiles_.get(graph, [&] { return imageFileKeys(graph, baseDir_); });
}

void PreviewPanel::checkEnvironmentVersion() {
    environmentVersion_ = environmentFile_.get(environmentPath, [&] {
        return environmentPath.empty() ? std::string() : ImageCache::fileKey(environmentPath);
    });
}

std::string PreviewPanel::imageFilesVersion() const {
    std::string joined;
    for (const std::string& k : imageFiles_.last()) joined += k + ";";
    return joined;
}

void PreviewPanel::setBaseDir(const std::string& baseDir) {
    baseDir_ = baseDir;
    imageFiles_.forget();
    worker_->setBaseDir(baseDir);
    if (compiler_) compiler_->setBaseDir(baseDir);
    compiledStructure_.reset();
}

bool PreviewPanel::compiling() const {
    return compiler_ && (deferredCompile_ || compiler_->busy()) && !(shown_ && submitted_ && shown_->request == *submitted_ && shown_->path == EvaluationPath::Specialised);
}

void PreviewPanel::resetCamera() {
    camera_ = OrbitCamera{};
    framed_ = false;
}

void PreviewPanel::restore(const ViewState& state) {
    camera_ = state.view.camera;
    wireframe = state.view.wireframe;
    grid = state.view.grid;
    msaa = state.view.msaa;
    environment = state.view.environment;
    environmentStrength = state.view.environmentStrength;
    environmentRotation = state.view.environmentRotation;
    environmentPath = state.view.environmentPath;
    background = state.view.background;
    difference = state.view.difference;
    layout = state.view.layout;
    viewportSize_ = state.view.size;
    framed_ = state.framedFor.has_value();
    if (framed_) framedSurface_ = *state.framedFor;
}

bool PreviewPanel::showing(const Graph& graph) const {
    return shown_ && shown_->request.graph == graph && shown_->request.view == view() && shown_->request.imageFiles == imageFiles_.last();
}

void PreviewPanel::update(const Graph& graph) {
    const RenderSettings settings = renderSettingsFor(graph.settings);
    if (!framed_ || framedSurface_ != settings.surface) {
        camera_.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) * 1.1, camera_.fovYDegrees, 0.85);
        framed_ = true;
        framedSurface_ = settings.surface;
    }
    checkEnvironmentVersion();
    PreviewRequest request{graph, view(), imageFiles(graph)};
    if (!(submitted_ && *submitted_ == request)) {
        const bool interpreterDraws = !(compiler_ && compiledStructure_ && *compiledStructure_ == structureOf(graph));
        if (interpreterDraws) worker_->submit(request);
        deferredCompile_.reset();
        if (compiler_ && interpreterDraws) {
            deferredCompile_ = request;
            deferredSince_ = std::chrono::steady_clock::now();
        } else if (compiler_) {
            compiler_->submit(request);
        }
        submitted_ = std::move(request);
    }
    // A new structure's compile starts once the interpreter's frame is out, or after kCompileDelay: on
    // a machine of few cores (llvmpipe on two) a compile beside that frame slows the frame the user
    // is waiting for, while the compiled images come later anyway.
    if (deferredCompile_ && (!worker_->busy() || std::chrono::steady_clock::now() - deferredSince_ > kCompileDelay)) {
        compiler_->submit(*deferredCompile_);
        deferredCompile_.reset();
    }
    if (compiler_)
        if (auto frame = compiler_->takeFinished()) {
            if (frame->failed) compiledStructure_.reset();
            else compiledStructure_ = structureOf(frame->request.graph);
            offer(std::move(*frame));
        }
    if (auto frame = worker_->takeFinished()) offer(std::move(*frame));
    // A render thread that cannot draw says so every frame: its requests are dropped, so no frame of
    // its own will tell again.
    diagnostics_ = shown_ ? shown_->diagnostics : Diagnostics{};
    for (const PreviewWorker* w : {worker_.get(), compiler_.get()})
        if (w)
            if (auto why = w->failure()) diagnostics_.push_back(Diagnostic::error(ErrorCode::Gpu, *why));
}

void PreviewPanel::offer(PreviewFrame frame) {
    const bool current = submitted_ && frame.request == *submitted_;
    const bool shownCurrent = shown_ && submitted_ && shown_->request == *submitted_;
    if (shownCurrent && !current) return;  // an older request's frame
    if (shownCurrent && shown_->path == EvaluationPath::Specialised && frame.path == EvaluationPath::Interpreted) return;
    // The compiler reports the same graph's problems (and its images stay): an interpreter's failure
    // adds nothing but a flash of the old image, or none where the interpreter itself cannot compile.
    if (frame.failed && frame.path == EvaluationPath::Interpreted && compiler_) return;
    shown_ = std::move(frame);
    // GPU times averaged over the frames drawn (one draw's time jumps with the driver's first-draw
    // work and the evaluation path); triangles as they are.
    for (int i = 0; i < 2; ++i) {
        if (!shown_->hasImage || !shown_->stats[i].gpuMs) continue;
        const double now = *shown_->stats[i].gpuMs;
        stats_[i].gpuMs = stats_[i].gpuMs ? 0.75 * *stats_[i].gpuMs + 0.25 * now : now;
        stats_[i].triangles = shown_->stats[i].triangles;
    }
    ++renders_;
}

std::optional<ImagePixels> PreviewPanel::pixels(int viewport) const {
    if (viewport < 0 || viewport > 2 || !hasImage()) return std::nullopt;
    const std::vector<std::uint8_t> rgba = gl::readTextureRGBA8(shown_->textures[viewport], shown_->width, shown_->height);
    ImagePixels image{shown_->width, shown_->height, 4, std::vector<float>(rgba.size())};
    for (std::size_t i = 0; i < rgba.size(); ++i) image.data[i] = rgba[i] / 255.0f;
    return image;
}

void PreviewPanel::drawViewport(int index, const char* label, float w, float h) {
    ImGui::BeginGroup();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    // GL's rows are bottom-up: flip v.
    if (hasImage()) ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(shown_->textures[index])), {w, h}, {0, 1}, {1, 0});
    else ImGui::Dummy({w, h});
    ImGui::SetCursorScreenPos(at);
    ImGui::PushID(index);
    ImGui::InvisibleButton("##orbit", {w, h}, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive()) {
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
            camera_.azimuthDegrees -= double(io.MouseDelta.x) * 0.5;
            camera_.elevationDegrees = std::clamp(camera_.elevationDegrees + double(io.MouseDelta.y) * 0.5, -89.0, 89.0);
        } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
            // Pan in the view plane, scaled so the point under the cursor follows it.
            const glm::mat4 view = camera_.view();
            const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
            const float scale = static_cast<float>(2.0 * camera_.distance * std::tan(glm::radians(camera_.fovYDegrees) * 0.5) / h);
            camera_.target += (-io.MouseDelta.x * right + io.MouseDelta.y * up) * scale;
        }
    }
    if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
        camera_.distance = std::clamp(camera_.distance * std::pow(0.9, double(io.MouseWheel)), 0.2, 200.0);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: drag to rotate, right/middle drag to pan, wheel to zoom", label);
    ImGui::PopID();
    // The caption wraps within its viewport's width, never runs past it.
    ImGui::PushTextWrapPos(at.x + w);
    if (index < 2) {
        const ViewportStats& s = stats_[index];
        char gpu[32] = "—";
        if (s.gpuMs) std::snprintf(gpu, sizeof gpu, "%.2f", *s.gpuMs);
        ImGui::TextWrapped("%s  %s ms GPU  %llu tris", label, gpu, static_cast<unsigned long long>(s.triangles));
    } else ImGui::TextWrapped("difference: red tessellated only, blue POM only, heat = depth");
    ImGui::PopTextWrapPos();
    ImGui::EndGroup();
}

void PreviewPanel::drawSurfaceChooser(MaterialSettings s) {
    // The parametric surfaces, then "Mesh…": a mesh (the shipped ones, or a path) drawn instead.
    const SettingDef& surfaceDef = settingDef("surface");
    std::vector<std::string> names;
    int surface = -1;
    for (const SettingChoice& c : surfaceDef.choices) {
        if (s.mesh.empty() && c.value == static_cast<int>(s.surface)) surface = static_cast<int>(names.size());
        names.emplace_back(c.label);
    }
    if (!s.mesh.empty()) surface = static_cast<int>(names.size());
    names.emplace_back(s.mesh.empty() ? "Mesh…" : "Mesh: " + std::filesystem::path(s.mesh).filename().string());
    std::vector<const char*> items;
    for (const std::string& n : names) items.push_back(n.c_str());
    ImGui::SetNextItemWidth(130);
    if (ImGui::Combo(std::string(surfaceDef.label).c_str(), &surface, items.data(), static_cast<int>(items.size())) && editSettings) {
        if (surface + 1 == static_cast<int>(items.size())) {
            ImGui::OpenPopup("Mesh");
        } else {
            s.surface = static_cast<SurfaceKind>(surfaceDef.choices[static_cast<std::size_t>(surface)].value);
            s.mesh.clear();
            editSettings(s, "surface");
        }
    }
    if (ImGui::BeginPopup("Mesh")) {
        ImGui::TextUnformatted("Draw a triangle mesh (.obj, .gltf, .glb) instead of the surface;");
        ImGui::TextUnformatted("or drop a mesh file onto the window.");
        for (const std::string& mesh : shippedMeshes)
            if (ImGui::Selectable(std::filesystem::path(mesh).filename().string().c_str()) && editSettings) {
                s.mesh = presetPathFor ? presetPathFor(mesh) : mesh;
                editSettings(s, "mesh");
            }
        ImGui::SetNextItemWidth(320);
        const bool entered = ImGui::InputTextWithHint("##meshpath", "path of a mesh file", meshPath_, sizeof meshPath_, ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::SameLine();
        if ((ImGui::Button("Use") || entered) && editSettings && meshPath_[0]) {
            s.mesh = presetPathFor ? presetPathFor(meshPath_) : std::string(meshPath_);
            editSettings(s, "mesh");
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

void PreviewPanel::drawEnvironmentControls() {
    // One row where the panel is wide enough; an item that would run past its right edge starts the next.
    const ImGuiStyle& style = ImGui::GetStyle();
    auto sameLineIfFits = [&](float width) {
        const float right = ImGui::GetItemRectMax().x + style.ItemSpacing.x + width;
        if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
    };
    auto labelled = [&](const char* label, float field) { return field + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label).x; };
    const float box = ImGui::GetFrameHeight();
    ImGui::Checkbox("environment", &environment);
    const std::string map = environmentPath.empty() ? "Map…" : "Map: " + std::filesystem::path(environmentPath).filename().string();
    // A fixed width (a long name is clipped), so the row's wrapping and the viewports' size do not
    // depend on the file's name.
    sameLineIfFits(140);
    if (ImGui::Button(map.c_str(), {140, 0})) ImGui::OpenPopup("Environment map");
    if (ImGui::IsItemHovered() && !environmentPath.empty()) ImGui::SetTooltip("%s", environmentPath.c_str());
    float strength = static_cast<float>(environmentStrength);
    sameLineIfFits(labelled("strength", 70));
    ImGui::SetNextItemWidth(70);
    if (ImGui::DragFloat("strength", &strength, 0.01f, 0.0f, 100.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp)) environmentStrength = strength;
    float rotation = static_cast<float>(environmentRotation);
    sameLineIfFits(labelled("rotation", 70));
    ImGui::SetNextItemWidth(70);
    if (ImGui::SliderFloat("rotation", &rotation, -180.0f, 180.0f, "%.0f°", ImGuiSliderFlags_AlwaysClamp)) environmentRotation = rotation;
    sameLineIfFits(labelled("background", box));
    ImGui::Checkbox("background", &background);
    if (ImGui::BeginPopup("Environment map")) {
        ImGui::TextUnformatted("An equirectangular environment map (.hdr, .exr): z up, its middle column along +x.");
        if (!shippedEnvironment.empty() && ImGui::Selectable((std::filesystem::path(shippedEnvironment).filename().string() + " (shipped)").c_str())) {
            environmentPath = shippedEnvironment;
            environment = true;
        }
        ImGui::SetNextItemWidth(360);
        const bool entered = ImGui::InputTextWithHint("##envpath", "path of a .hdr or .exr file", environmentPathEdit_,
                                                      sizeof environmentPathEdit_, ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::SameLine();
        if ((ImGui::Button("Use") || entered) && environmentPathEdit_[0]) {
            environmentPath = std::filesystem::absolute(environmentPathEdit_).lexically_normal().string();
            environment = true;
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

void PreviewPanel::draw(const Graph& graph) {
    update(graph);

    // Controls: surface, height scale, light, wireframe, difference, reset.
    // Ranges, labels and surface names from core/settings_table.h; `what` is the setting's key.
    MaterialSettings s = graph.settings;
    drawSurfaceChooser(s);
    ImGui::SameLine();
    const SettingDef& heightDef = settingDef("heightScale");
    float height = static_cast<float>(s.heightScale);
    ImGui::SetNextItemWidth(110);
    if (ImGui::DragFloat(std::string(heightDef.label).c_str(), &height, 0.01f, static_cast<float>(heightDef.min),
                         static_cast<float>(heightDef.max), "%.3f", ImGuiSliderFlags_AlwaysClamp) &&
        editSettings) {
        s.heightScale = height;
        editSettings(s, "heightScale");
    }
    ImGui::SameLine();
    const SettingDef& lightDef = settingDef("lightDirection");
    float light[3] = {static_cast<float>(s.lightDirection[0]), static_cast<float>(s.lightDirection[1]), static_cast<float>(s.lightDirection[2])};
    ImGui::SetNextItemWidth(170);
    if (ImGui::DragFloat3(std::string(lightDef.label).c_str(), light, 0.01f, static_cast<float>(lightDef.min),
                          static_cast<float>(lightDef.max), "%.2f", ImGuiSliderFlags_AlwaysClamp) &&
        editSettings) {
        s.lightDirection = {light[0], light[1], light[2]};
        editSettings(s, "lightDirection");
    }
    ImGui::Checkbox("wireframe", &wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("grid", &grid);
    ImGui::SameLine();
    ImGui::Checkbox("MSAA", &msaa);
    ImGui::SameLine();
    ImGui::Checkbox("difference", &difference);
    ImGui::SameLine();
    int shownLayout = static_cast<int>(layout);
    const char* layouts[] = {"side by side", "tessellated", "POM"};
    ImGui::SetNextItemWidth(120);
    if (ImGui::Combo("##layout", &shownLayout, layouts, 3)) layout = static_cast<PreviewLayout>(shownLayout);
    ImGui::SameLine();
    if (ImGui::Button("Reset camera")) resetCamera();
    drawEnvironmentControls();

    // Each viewport as large as the panel allows (the images are rendered at that size, in the
    // framebuffer's pixels): the columns share the width, the captions and status take three lines.
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const bool both = layout == PreviewLayout::SideBySide;
    const int columns = (both ? 2 : 1) + (difference ? 1 : 0);
    const float w = std::max((avail.x - spacing * float(columns - 1)) / float(columns), 16.0f);
    const float h = std::clamp(avail.y - ImGui::GetTextLineHeightWithSpacing() * (caption.empty() ? 3 : 4), 16.0f, w * 1.25f);
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    // Whole multiples of 8 pixels, so a panel dragged wider asks for a new size now and then, not every frame.
    auto pixels8 = [](float x) { return std::max(16, static_cast<int>(std::lround(x / 8.0f)) * 8); };
    viewportSize_ = {pixels8(w * std::max(scale.x, 1.0f)), pixels8(h * std::max(scale.y, 1.0f))};
    bool first = true;
    auto next = [&] {
        if (!first) ImGui::SameLine();
        first = false;
    };
    if (!caption.empty()) ImGui::TextColored({0.55f, 0.8f, 1.0f, 1.0f}, "%s", caption.c_str());
    if (layout != PreviewLayout::Pom) next(), drawViewport(0, "tessellated", w, h);
    if (layout != PreviewLayout::Tessellated) next(), drawViewport(1, "POM", w, h);
    if (difference) next(), drawViewport(2, "difference", w, h);
    int errors = 0;
    for (const Diagnostic& d : diagnostics_) errors += d.severity == Severity::Error;
    if (showingOlder()) ImGui::TextColored({1, 0.4f, 0.3f, 1}, "%d problem(s): showing the last good version (see the nodes)", errors);
    else if (!showing(graph)) ImGui::TextDisabled("updating…");
    else if (shown_->samples > 1) ImGui::TextDisabled("%d×%d each, %d× MSAA", shown_->width, shown_->height, shown_->samples);
    else ImGui::TextDisabled("%d×%d each", shown_->width, shown_->height);
    if (shown_) {
        // Which code drew the images, and a spinner while the generated programs compile.
        ImGui::SameLine();
        const char* path = shown_->path == EvaluationPath::Interpreted ? "interpreted" : "compiled";
        if (compiling()) {
            static const char* kSpinner[] = {"|", "/", "-", "\\"};
            ImGui::TextDisabled("· %s · compiling %s", path, kSpinner[static_cast<int>(ImGui::GetTime() * 8.0) % 4]);
        } else {
            ImGui::TextDisabled("· %s", path);
        }
    }
    // A map that cannot be used, on the status line and unwrapped, so the viewports keep their size
    // (the whole message in its tooltip): the images are lit by the directional light alone.
    if (const std::string why = environmentError(); !why.empty()) {
        ImGui::SameLine();
        ImGui::TextColored({1, 0.4f, 0.3f, 1}, "· %s; lit without it", why.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", why.c_str());
    }
}

}  // namespace relevo::editor
