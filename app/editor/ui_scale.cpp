// The UI scale setting: read, written and applied.
#include "app/editor/ui_scale.h"

#include <imgui.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/recent_files.h"

namespace relevo::editor {
namespace {

std::string settingsPath() {
    const std::string dir = relevoConfigDir();
    return dir.empty() ? std::string() : (std::filesystem::path(dir) / "editor-settings.json").string();
}

}  // namespace

float loadUiScale(std::string& ignored) {
    const std::string path = settingsPath();
    if (path.empty()) return 1.0f;
    const Result<std::string> text = readOwnRegularFile(path, 4096);
    if (!text) {
        if (text.error().code != ErrorCode::FileMissing) ignored = locatedMessage(text.error());
        return 1.0f;
    }
    const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_object() && j.contains("ui_scale") && j["ui_scale"].is_number())
        for (float s : kUiScales)
            if (std::abs(j["ui_scale"].get<double>() - s) < 1e-6) return s;
    ignored = path + ": ignored: expected {\"ui_scale\": 0.75, 1, 1.25, 1.5 or 2}";
    return 1.0f;
}

Status saveUiScale(float scale) {
    const std::string path = settingsPath();
    if (path.empty()) return Diagnostic::error(ErrorCode::FileIo, "no config folder (neither XDG_CONFIG_HOME nor HOME is set)");
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    return writeFileAtomically(path, nlohmann::json{{"ui_scale", scale}}.dump(2) + "\n");
}

void applyUiScale(float scale, float monitorScale) {
    ImGuiStyle style;
    ImGui::StyleColorsDark(&style);
    style.ScaleAllSizes(scale * monitorScale);
    ImGui::GetStyle() = style;
    // The font is rasterised at the monitor's scale; the UI scale stretches it.
    ImGui::GetIO().FontGlobalScale = scale;
}

}  // namespace relevo::editor
