// The export dialogs and the exports they run.
#include "app/editor/export_dialogs.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "app/image/oiio_image_loader.h"
#include "app/mesh/mesh_loader.h"
#include "app/render/material_export.h"
#include "core/bounds.h"
#include "core/limits.h"
#include "core/mesh_domain.h"
#include "core/render_settings.h"
#include "core/surface.h"

namespace relevo::editor {
namespace fs = std::filesystem;
namespace {

std::string folderOf(const Document& doc) { return doc.path().empty() ? std::string() : fs::absolute(doc.path()).parent_path().string(); }

// "marble" for marble.json, and the folder beside it (the working directory for an unsaved document).
std::string stemOf(const std::string& documentPath) {
    return documentPath.empty() ? std::string("untitled") : fs::path(documentPath).stem().string();
}
fs::path dirOf(const std::string& documentPath) { return documentPath.empty() ? fs::path(".") : fs::absolute(documentPath).parent_path(); }

// The export's inputs for the document, as relevo export's defaults give them.
ExportInputs exportInputs(const std::string& documentPath, const std::string& folder, const RenderSettings& settings,
                          ImageLoader* images) {
    ExportInputs inputs;
    inputs.sourceName = documentPath.empty() ? std::string("untitled.json") : fs::path(documentPath).filename().string();
    inputs.baseDir = folder;
    inputs.settings = settings;
    inputs.camera = defaultExportCamera(settings);
    inputs.size = kDefaultExportSize;
    inputs.images = images;
    return inputs;
}

// Without a GL context: everything but the maps, with the guaranteed bounds sizing and framing.
Status exportWithoutMaps(const Graph& graph, const std::string& documentPath, const std::string& folder, const std::string& dir) {
    RenderSettings settings = renderSettingsFor(graph.settings);
    OiioImageLoader images;
    const ValidatedGraph validated = validate(graph);
    applyDisplacementBounds(settings, displacementBoundsOf(graphBounds(graph, validated, surfaceDomain(settings.surface, settings.shape),
                                                                       &images, folder)));
    auto mesh = loadMeshShared(graph.settings.mesh, folder);  // as relevo export loads it
    if (!mesh) return std::move(mesh).error();
    ExportInputs inputs = exportInputs(documentPath, folder, settings, &images);
    if (*mesh)
        inputs.mesh = exportMeshOf(**mesh, settings, displacementBoundsOf(graphBounds(graph, validated, meshDomain(**mesh), &images, folder)));
    return exportShaderSet(graph, inputs, dir);
}

// Where a GL context is current (the render thread's): bake as relevo export does, then export.
Status exportWithMaps(const Graph& graph, const std::string& documentPath, const std::string& folder, const std::string& dir) {
    OiioImageLoader images;
    GLint maxLevel = 64;
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
    MaterialRenderer renderer(&images, folder, maxLevel);
    Diagnostics diagnostics;
    if (!renderer.setGraph(graph, diagnostics))
        return diagnostics.empty() ? Diagnostic::error(ErrorCode::Internal, "the graph cannot be drawn") : diagnostics.front();
    RenderSettings settings = renderSettingsFor(graph.settings);
    auto baked = bakeForExport(renderer, 1024, settings, diagnostics);
    if (!baked) return std::move(baked).error();
    settings.heightRange = {baked->hmin, baked->hmax};
    applyDisplacementBounds(settings, renderer.displacementBounds(settings.surface, settings.shape));
    ExportInputs inputs = exportInputs(documentPath, folder, settings, &images);
    auto mesh = loadMeshShared(graph.settings.mesh, folder);  // as relevo export loads it
    if (!mesh) return std::move(mesh).error();
    if (*mesh) {
        if (Status uploaded = renderer.setMesh(*mesh); !uploaded) return uploaded;
        inputs.mesh = exportMeshOf(**mesh, settings, renderer.meshDisplacementBounds());
    }
    inputs.maxTessLevel = maxLevel;
    inputs.maps = &*baked;
    inputs.writeMap = [](const std::string& p, const ImagePixels& pixels, int bits) { return writeImage(p, pixels, bits); };
    return exportShaderSet(graph, inputs, dir);
}

}  // namespace

std::shared_ptr<GpuExport> startGlslExport(PreviewWorker& worker, const Document& doc, const std::string& dir) {
    auto job = std::make_shared<GpuExport>();
    job->what_ = "GLSL to " + dir;
    worker.submitJob([job, graph = doc.graph(), path = doc.path(), folder = folderOf(doc), dir](bool run) {
        const Status exported = run ? exportWithMaps(graph, path, folder, dir) : exportWithoutMaps(graph, path, folder, dir);
        job->ok_ = exported.ok();
        if (!exported) job->error_ = locatedMessage(exported.error());
        else if (!run) job->what_ += " without baked maps (the render thread cannot draw: its OpenGL context failed)";
        job->done_.store(true);
    });
    return job;
}

namespace {

// The bake itself, where a GL context is current (the render thread's).
bool bakeMaps(const Graph& graph, const std::string& folder, const std::string& heightPath, const std::string& normalPath, int size,
              std::string& error) {
    OiioImageLoader images;
    GLint maxLevel = 64;
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
    MaterialRenderer renderer(&images, folder, maxLevel);
    Diagnostics diagnostics;
    if (!renderer.setGraph(graph, diagnostics)) {
        error = diagnostics.empty() ? std::string("the graph cannot be drawn") : formatDiagnostic(diagnostics.front());
        return false;
    }
    const Result<BakedMaps> maps = exportBakedMaps(renderer, size, renderSettingsFor(graph.settings), heightPath, normalPath,
                                                   [](const std::string& p, const ImagePixels& pixels) { return writeImage(p, pixels, 16); },
                                                   diagnostics);
    if (!maps) error = locatedMessage(maps.error());
    return maps.ok();
}

}  // namespace

std::shared_ptr<GpuExport> startMapExport(PreviewWorker& worker, const Document& doc, const std::string& heightPath,
                                          const std::string& normalPath, int size) {
    auto job = std::make_shared<GpuExport>();
    job->what_ = "baked maps to " + heightPath;
    worker.submitJob([job, graph = doc.graph(), folder = folderOf(doc), heightPath, normalPath, size](bool run) {
        if (run) job->ok_ = bakeMaps(graph, folder, heightPath, normalPath, size, job->error_);
        else job->error_ = "the render thread cannot draw (its OpenGL context failed)";
        job->done_.store(true);
    });
    return job;
}

void GpuExport::report(EditorLog& log) {
    if (!done() || std::exchange(reported_, true)) return;
    if (ok_) log.info("exported " + what_);
    else log.error("export " + what_ + ": " + error_);
}

void ExportDialogs::showGlsl(const std::string& documentPath) {
    std::snprintf(dir_, sizeof dir_, "%s", (dirOf(documentPath) / (stemOf(documentPath) + "-glsl")).string().c_str());
    openGlsl_ = true;
}

void ExportDialogs::showMaps(const std::string& documentPath) {
    std::snprintf(height_, sizeof height_, "%s", (dirOf(documentPath) / (stemOf(documentPath) + "-height.png")).string().c_str());
    std::snprintf(normal_, sizeof normal_, "%s", (dirOf(documentPath) / (stemOf(documentPath) + "-normal.png")).string().c_str());
    openMaps_ = true;
}

void ExportDialogs::draw(const Document& doc, EditorLog& log, PreviewWorker& worker) {
    if (std::exchange(openGlsl_, false)) ImGui::OpenPopup("Export GLSL");
    if (std::exchange(openMaps_, false)) ImGui::OpenPopup("Export baked maps");
    if (ImGui::BeginPopupModal("Export GLSL", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextDisabled("The shader set, material.glsl, baked maps, uniforms.json and README.md, as relevo export writes them.");
        ImGui::SetNextItemWidth(520);
        ImGui::InputText("folder", dir_, sizeof dir_);
        if (runningGlsl_ && runningGlsl_->done()) {
            runningGlsl_->report(log);
            if (runningGlsl_->ok()) ImGui::CloseCurrentPopup();  // a failure is in the log; the dialog stays to try again
            runningGlsl_.reset();
        }
        ImGui::BeginDisabled(runningGlsl_ != nullptr);
        if (ImGui::Button(runningGlsl_ ? "Exporting…" : "Export")) runningGlsl_ = startGlslExport(worker, doc, dir_);
        ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (ImGui::BeginPopupModal("Export baked maps", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextDisabled("16-bit height and normal maps, as relevo bake writes them.");
        ImGui::SetNextItemWidth(520);
        ImGui::InputText("height map", height_, sizeof height_);
        ImGui::SetNextItemWidth(520);
        ImGui::InputText("normal map", normal_, sizeof normal_);
        ImGui::SetNextItemWidth(120);
        ImGui::InputInt("size", &size_);
        size_ = std::clamp(size_, 1, limits::kBakeSize);
        if (running_ && running_->done()) {
            running_->report(log);
            if (running_->ok()) ImGui::CloseCurrentPopup();  // a failure is in the log: the dialog stays to try again
            running_.reset();
        }
        ImGui::BeginDisabled(running_ != nullptr);
        if (ImGui::Button(running_ ? "Exporting…" : "Export")) running_ = startMapExport(worker, doc, height_, normal_, size_);
        ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();  // a bake in flight finishes and is logged
        ImGui::EndPopup();
    } else if (running_ && running_->done()) {
        running_->report(log);
        running_.reset();
    }
    if (runningGlsl_ && runningGlsl_->done() && !ImGui::IsPopupOpen("Export GLSL")) {
        runningGlsl_->report(log);
        runningGlsl_.reset();
    }
}

}  // namespace relevo::editor
