// The work session's modal prompts: unsaved changes (before New, Open, Quit) and start-up recovery.
#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/editor/work_session.h"

namespace relevo::editor {

void WorkSession::drawPrompts() {
    drawUnsavedPrompt();
    drawRecoveryPrompt();
}

void WorkSession::drawUnsavedPrompt() {
    if (openPrompt_) {
        ImGui::OpenPopup("Unsaved changes");
        openPrompt_ = false;
    }
    if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("The material has unsaved changes. Save them before %s?", promptWhat_.c_str());
    const char* choice = nullptr;
    if (ImGui::Button("Save")) choice = "save";
    ImGui::SameLine();
    if (ImGui::Button("Discard")) choice = "discard";
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) choice = "cancel";
    if (choice) resolvePrompt(choice);
    if (choice || !afterPrompt_ || awaitingSaveAs_) ImGui::CloseCurrentPopup();  // answered (perhaps by a script)
    ImGui::EndPopup();
}

void WorkSession::drawRecoveryPrompt() {
    if (openRecovery_) {
        ImGui::OpenPopup("Recover unsaved work");
        openRecovery_ = false;
    }
    if (!ImGui::BeginPopupModal("Recover unsaved work", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    if (recoveries_.empty()) ImGui::CloseCurrentPopup();  // answered by a script
    else {
        const Autosave::Recovery& r = recoveries_.front();
        ImGui::Text("Relevo did not exit cleanly. Autosaved work was found for %s.",
                    r.documentPath.empty() ? "an unsaved material" : r.documentPath.c_str());
        if (ImGui::Button("Recover")) answerRecovery(true);
        ImGui::SameLine();
        if (ImGui::Button("Discard")) answerRecovery(false);
    }
    ImGui::EndPopup();
}

}  // namespace relevo::editor
