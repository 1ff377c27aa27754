// The Open and Save-as file browser.
#include "app/editor/file_browser.h"

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace relevo::editor {
namespace fs = std::filesystem;

void FileBrowser::show(Mode mode, const std::string& documentPath) {
    mode_ = mode;
    openRequested_ = true;
    std::error_code ec;
    dir_ = documentPath.empty() ? fs::current_path(ec).string() : fs::absolute(documentPath, ec).parent_path().string();
    const std::string name = documentPath.empty() ? std::string("material.json") : fs::path(documentPath).filename().string();
    std::snprintf(name_, sizeof name_, "%s", name.c_str());
}

std::optional<FileBrowser::Choice> FileBrowser::draw() {
    const char* title = mode_ == Mode::SaveAs ? "Save material as" : "Open material";
    if (openRequested_) {
        openRequested_ = false;
        closeRequested_ = false;
        ImGui::OpenPopup(title);
    }
    ImGui::SetNextWindowSize({640, 460}, ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(title, nullptr)) return std::nullopt;
    ImGui::TextUnformatted(dir_.c_str());
    if (ImGui::Button("Up")) dir_ = fs::path(dir_).parent_path().string();
    ImGui::SameLine();
    ImGui::TextDisabled(mode_ == Mode::SaveAs ? "presets (*.json)" : "presets (*.json); drop images on the window");
    std::vector<fs::directory_entry> dirs, files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_, fs::directory_options::skip_permission_denied, ec)) {
        const std::string name = e.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (e.is_directory(ec)) dirs.push_back(e);
        else if (e.path().extension() == ".json") files.push_back(e);
    }
    auto byName = [](const fs::directory_entry& x, const fs::directory_entry& y) { return x.path().filename() < y.path().filename(); };
    std::sort(dirs.begin(), dirs.end(), byName);
    std::sort(files.begin(), files.end(), byName);
    std::string chosen;
    if (ImGui::BeginChild("##files", {0, -ImGui::GetFrameHeightWithSpacing() * 2}, true)) {
        for (const auto& d : dirs)
            if (ImGui::Selectable(("[dir] " + d.path().filename().string()).c_str())) dir_ = d.path().string();
        for (const auto& f : files) {
            const std::string name = f.path().filename().string();
            if (ImGui::Selectable(name.c_str(), name == name_, ImGuiSelectableFlags_AllowDoubleClick)) {
                std::snprintf(name_, sizeof name_, "%s", name.c_str());
                if (ImGui::IsMouseDoubleClicked(0)) chosen = f.path().string();
            }
        }
    }
    ImGui::EndChild();
    ImGui::SetNextItemWidth(400);
    const bool enter = ImGui::InputText("file name", name_, sizeof name_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button(mode_ == Mode::SaveAs ? "Save" : "Open") || enter)
        chosen = fs::path(name_).is_absolute() ? std::string(name_) : (fs::path(dir_) / name_).string();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) closeRequested_ = true;
    if (closeRequested_) {
        closeRequested_ = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    if (chosen.empty()) return std::nullopt;
    return Choice{mode_, chosen};
}

}  // namespace relevo::editor
