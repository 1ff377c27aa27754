// The preset browser: thumbnails of the shipped materials, rendered one per frame.
#include "app/editor/preset_browser.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "app/image/oiio_image_loader.h"
#include "app/render/material_renderer.h"
#include "core/preset.h"
#include "core/render_settings.h"
#include "core/surface.h"

namespace relevo::editor {
namespace fs = std::filesystem;
namespace {
constexpr int kWidth = 112, kHeight = 84;
}

void PresetBrowser::renderThumbnail(Entry& entry) {
    PresetLoad load = loadPresetFile(entry.path);
    if (!load.preset) return;
    OiioImageLoader images;
    MaterialRenderer renderer(&images, fs::path(entry.path).parent_path().string(), 64);
    Diagnostics d;
    entry.image = gl::RenderTarget::create({kWidth, kHeight, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
    if (!entry.image || !renderer.setGraph(load.preset->graph, d)) return;
    GLint previous = 0, viewport[4];
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glGetIntegerv(GL_VIEWPORT, viewport);
    entry.image->bind();
    entry.image->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f));
    RenderSettings settings = renderSettingsFor(load.preset->graph.settings);
    settings.tessInner = settings.tessOuter = 16;
    OrbitCamera camera;
    camera.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) * 1.1, camera.fovYDegrees, 0.85);
    renderer.draw(ProgramKind::Tessellated, settings, camera, double(kWidth) / kHeight, d);
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

std::optional<std::string> PresetBrowser::draw() {
    if (presets_.empty() && !dir_.empty()) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir_, ec))
            if (e.path().extension() == ".json") presets_.push_back({e.path().string(), e.path().stem().string(), std::nullopt, false});
        std::sort(presets_.begin(), presets_.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; });
    }
    std::optional<std::string> clicked;
    ImGui::SetNextWindowSize({520, 420}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Presets", &visible)) {
        // One thumbnail rendered per frame (a compile each on llvmpipe); kept for the session.
        for (Entry& p : presets_)
            if (!p.tried) {
                p.tried = true;
                renderThumbnail(p);
                break;
            }
        int column = 0;
        for (Entry& p : presets_) {
            ImGui::PushID(p.path.c_str());
            ImGui::BeginGroup();
            const bool click = p.image ? ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(p.image->colorTexture())),
                                                            {kWidth, kHeight}, {0, 1}, {1, 0})
                                       : ImGui::Button("…", {kWidth + 6, kHeight + 6});
            ImGui::TextUnformatted(p.name.c_str());
            ImGui::EndGroup();
            if (click) clicked = p.path;
            ImGui::PopID();
            if (++column % 4 != 0) ImGui::SameLine();
        }
    }
    ImGui::End();
    return clicked;
}

}  // namespace relevo::editor
