// The export dialogs and the exports they run.
#include "app/editor/export_dialogs.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "app/image/oiio_image_loader.h"
#include "app/render/material_export.h"
#include "core/bounds.h"
#include "core/limits.h"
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

}  // namespace

Status exportDocumentGlsl(const Document& doc, const std::string& dir, EditorLog& log) {
    RenderSettings settings = renderSettingsFor(doc.graph().settings);
    // The guaranteed bounds size and cull patches and frame the camera in uniforms.json, as relevo export.
    OiioImageLoader images;
    applyDisplacementBounds(settings, displacementBoundsOf(graphBounds(doc.graph(), validate(doc.graph()),
                                                                       surfaceDomain(settings.surface, settings.shape), &images, folderOf(doc))));
    ExportInputs inputs;
    inputs.sourceName = doc.path().empty() ? std::string("untitled.json") : fs::path(doc.path()).filename().string();
    inputs.baseDir = folderOf(doc);
    inputs.settings = settings;
    inputs.camera = defaultExportCamera(settings);
    inputs.size = kDefaultExportSize;
    inputs.images = &images;
    // No GL context on this (the UI) thread, so no bake: the folder has everything but the maps, and
    // uniforms.json and README.md say so (relevo export bakes them; docs/LIMITS.md).
    Status exported = exportShaderSet(doc.graph(), inputs, dir);
    if (exported) log.info("exported GLSL to " + dir + " without baked maps (the POM program needs them; relevo export bakes them)");
    else log.error("export GLSL: " + locatedMessage(exported.error()));
    return exported;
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

std::shared_ptr<MapExport> startMapExport(PreviewWorker& worker, const Document& doc, const std::string& heightPath,
                                          const std::string& normalPath, int size) {
    auto job = std::make_shared<MapExport>();
    job->heightPath_ = heightPath;
    worker.submitJob([job, graph = doc.graph(), folder = folderOf(doc), heightPath, normalPath, size](bool run) {
        if (run) job->ok_ = bakeMaps(graph, folder, heightPath, normalPath, size, job->error_);
        else job->error_ = "the render thread cannot draw (its OpenGL context failed)";
        job->done_.store(true);
    });
    return job;
}

void MapExport::report(EditorLog& log) {
    if (!done() || std::exchange(reported_, true)) return;
    if (ok_) log.info("exported baked maps to " + heightPath_);
    else log.error("export baked maps: " + error_);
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
        ImGui::TextDisabled("The shader set and uniforms.json, as relevo export writes them.");
        ImGui::SetNextItemWidth(520);
        ImGui::InputText("folder", dir_, sizeof dir_);
        // A failure is in the log; the dialog stays open to try again.
        if (ImGui::Button("Export") && exportDocumentGlsl(doc, dir_, log)) ImGui::CloseCurrentPopup();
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
}

}  // namespace relevo::editor
