// The preset browser: thumbnails of the shipped materials, rendered on the render thread.
#include "app/editor/preset_browser.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "app/gl/render_target.h"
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

std::vector<std::uint8_t> PresetBrowser::renderThumbnail(const std::string& presetPath) {
    PresetLoad load = loadPresetFile(presetPath);
    if (!load.preset) return {};
    OiioImageLoader images;
    MaterialRenderer renderer(&images, fs::path(presetPath).parent_path().string(), 64);
    Diagnostics d;
    Result<gl::RenderTarget> target = gl::RenderTarget::create({kWidth, kHeight, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
    if (!target || !renderer.setGraph(load.preset->graph, d)) return {};
    target->bind();
    target->clear(glm::vec4(0.09f, 0.09f, 0.11f, 1.0f));
    RenderSettings settings = renderSettingsFor(load.preset->graph.settings);
    settings.tessInner = settings.tessOuter = 16;
    OrbitCamera camera;
    camera.distance = framingDistance(surfaceMaxExtent(settings.surface, settings.shape) * 1.1, camera.fovYDegrees, 0.85);
    renderer.draw(ProgramKind::Tessellated, settings, camera, double(kWidth) / kHeight, d);
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return gl::readTextureRGBA8(target->colorTexture(), kWidth, kHeight);
}

int PresetBrowser::thumbnails() const {
    return static_cast<int>(std::count_if(presets_.begin(), presets_.end(), [](const Entry& p) { return p.texture.id() != 0; }));
}

std::optional<std::string> PresetBrowser::draw(PreviewWorker& worker) {
    if (presets_.empty() && !dir_.empty()) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir_, ec))
            if (e.path().extension() == ".json") presets_.push_back({e.path().string(), e.path().stem().string(), {}, nullptr, false});
        std::sort(presets_.begin(), presets_.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; });
    }
    // Finished renders become textures; then the next thumbnail goes to the render thread.
    bool inFlight = false;
    for (Entry& p : presets_) {
        if (!p.render) continue;
        if (!p.render->done.load()) {
            inFlight = true;
            continue;
        }
        if (p.render->rgba.size() == std::size_t(kWidth) * kHeight * 4) {
            p.texture = gl::Texture::create(GL_TEXTURE_2D);
            glTextureStorage2D(p.texture.id(), 1, GL_RGBA8, kWidth, kHeight);
            glTextureParameteri(p.texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTextureSubImage2D(p.texture.id(), 0, 0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, p.render->rgba.data());
        }
        p.render.reset();
    }
    if (!inFlight)
        for (Entry& p : presets_)
            if (!p.tried) {
                p.tried = true;
                p.render = std::make_shared<Render>();
                worker.submitJob([render = p.render, path = p.path](bool run) {
                    if (run) render->rgba = renderThumbnail(path);
                    render->done.store(true);
                });
                break;
            }
    std::optional<std::string> clicked;
    ImGui::SetNextWindowSize({520, 420}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Presets", &visible)) {
        int column = 0;
        for (Entry& p : presets_) {
            ImGui::PushID(p.path.c_str());
            ImGui::BeginGroup();
            const bool click = p.texture.id() ? ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(p.texture.id())), {kWidth, kHeight})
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
