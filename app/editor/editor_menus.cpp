// The main menu bar and the global shortcuts (menu items record where they were drawn, for scripts).
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/editor/editor_app.h"
#include "app/editor/ui_scale.h"

namespace relevo::editor {

std::optional<std::pair<ImVec2, ImVec2>> EditorApp::menuRect(const std::string& path) const {
    auto it = menuRects_.find(path);
    if (it == menuRects_.end() || it->second.frame + 1 < frame_) return std::nullopt;
    return std::pair{it->second.min, it->second.max};
}

bool EditorApp::beginMenu(const std::string& key, const char* label) {
    const bool open = ImGui::BeginMenu(label);
    menuRects_[key] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), frame_};
    return open;
}

bool EditorApp::menuItem(const std::string& key, const char* label, const char* shortcut, bool enabled) {
    const bool clicked = ImGui::MenuItem(label, shortcut, false, enabled);
    menuRects_[key] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), frame_};
    return clicked;
}

void EditorApp::chooseFile(const FileBrowser::Choice& choice) {
    if (choice.mode == FileBrowser::Mode::Open) {
        fileBrowser_.close();
        session_.requestOpen(choice.path);
        return;
    }
    if (session_.save(choice.path)) {  // a failed save is in the log; the browser stays open
        fileBrowser_.close();
        session_.savedAs();  // "Save" in the unsaved-changes prompt of a material without a file
    }
}

void EditorApp::toggleSelectedPreviews() {
    if (!thumbnails_) return;
    for (NodeId id : canvas_.selection())
        if (!thumbnails_->hidden.erase(id)) thumbnails_->hidden.insert(id);
}

void EditorApp::globalShortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    Document& doc = session_.document();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (io.KeyCtrl && !io.KeyShift && pressed(GLFW_KEY_Z)) doc.undo();
    if (io.KeyCtrl && ((io.KeyShift && pressed(GLFW_KEY_Z)) || pressed(GLFW_KEY_Y))) doc.redo();
    if (io.KeyCtrl && pressed(GLFW_KEY_S)) {
        if (io.KeyShift) fileBrowser_.show(FileBrowser::Mode::SaveAs, doc.path());
        else session_.saveOrAsk();
    }
    if (io.KeyCtrl && pressed(GLFW_KEY_O)) fileBrowser_.show(FileBrowser::Mode::Open, doc.path());
    if (io.KeyCtrl && pressed(GLFW_KEY_N)) session_.requestNew();
    if (!io.KeyCtrl && !io.KeyShift && pressed(GLFW_KEY_P)) toggleSelectedPreviews();
    if (!io.KeyCtrl && io.KeyShift && pressed(GLFW_KEY_P)) canvas_.arrange();
    if (!io.KeyCtrl && !io.KeyShift && pressed(GLFW_KEY_M)) canvas_.toggleMuteSelection();
    if (!io.KeyCtrl && !io.KeyShift && pressed(GLFW_KEY_H)) canvas_.toggleCollapseSelection();
    if (pressed(GLFW_KEY_F1)) showShortcuts_ = !showShortcuts_;
}

void EditorApp::drawMenus() {
    if (!ImGui::BeginMainMenuBar()) return;
    Document& doc = session_.document();
    if (beginMenu("File", "File")) {
        if (menuItem("File/New", "New", "Ctrl+N")) session_.requestNew();
        if (menuItem("File/Open…", "Open…", "Ctrl+O")) fileBrowser_.show(FileBrowser::Mode::Open, doc.path());
        if (beginMenu("File/Open Recent", "Open Recent")) {
            const auto& recent = session_.recent().entries();
            if (recent.empty()) ImGui::TextDisabled("(none)");
            for (std::size_t i = 0; i < recent.size(); ++i) {
                const std::string path = recent[i];
                if (menuItem("File/Open Recent/" + std::to_string(i), path.c_str())) session_.requestOpen(path);
            }
            ImGui::EndMenu();
        }
        if (menuItem("File/Presets…", "Presets…")) presetBrowser_.visible = true;
        if (menuItem("File/Save", "Save", "Ctrl+S")) session_.saveOrAsk();
        if (menuItem("File/Save as…", "Save as…", "Ctrl+Shift+S")) fileBrowser_.show(FileBrowser::Mode::SaveAs, doc.path());
        ImGui::Separator();
        if (menuItem("File/Export GLSL…", "Export GLSL…", nullptr, doc.validated().ok)) exports_.showGlsl(doc.path());
        if (menuItem("File/Export baked maps…", "Export baked maps…", nullptr, doc.validated().ok)) exports_.showMaps(doc.path());
        ImGui::Separator();
        if (menuItem("File/Quit", "Quit")) close();
        ImGui::EndMenu();
    }
    if (beginMenu("Edit", "Edit")) {
        const auto& stack = doc.stack();
        const std::string undoLabel = stack.canUndo() ? "Undo " + stack.history()[stack.position() - 1] : std::string("Undo");
        const std::string redoLabel = stack.canRedo() ? "Redo " + stack.history()[stack.position()] : std::string("Redo");
        if (menuItem("Edit/Undo", undoLabel.c_str(), "Ctrl+Z", stack.canUndo())) doc.undo();
        if (menuItem("Edit/Redo", redoLabel.c_str(), "Ctrl+Shift+Z", stack.canRedo())) doc.redo();
        if (menuItem("Edit/History", "History", nullptr)) showHistory_ = true;
        ImGui::Separator();
        const bool any = !canvas_.selection().empty();
        if (menuItem("Edit/Cut", "Cut", "Ctrl+X", any)) canvas_.cut();
        if (menuItem("Edit/Copy", "Copy", "Ctrl+C", any)) canvas_.copy();
        if (menuItem("Edit/Paste", "Paste", "Ctrl+V")) canvas_.paste();
        if (menuItem("Edit/Duplicate", "Duplicate", "Ctrl+D", any)) canvas_.duplicate();
        if (menuItem("Edit/Delete", "Delete", "Del", any)) canvas_.deleteSelection();
        if (menuItem("Edit/Mute", "Mute / unmute (bypass)", "M", any)) canvas_.toggleMuteSelection();
        if (menuItem("Edit/Collapse", "Collapse / expand", "H", any)) canvas_.toggleCollapseSelection();
        if (menuItem("Edit/Group", "Group", "Ctrl+G", any && !canvas_.openedGroup())) canvas_.groupSelection();
        if (menuItem("Edit/Ungroup", "Ungroup", "Ctrl+Alt+G", canvas_.selectedGroup() || canvas_.openedGroup())) canvas_.ungroupSelection();
        if (canvas_.openedGroup()) {
            if (menuItem("Edit/Close group", "Close group", "Tab")) canvas_.closeGroup();
        } else if (menuItem("Edit/Open group", "Open group", "Tab", canvas_.selectedGroup().has_value())) {
            canvas_.openGroup(*canvas_.selectedGroup());
        }
        if (menuItem("Edit/Select all", "Select all", "Ctrl+A")) canvas_.selectAll();
        if (menuItem("Edit/Arrange", "Arrange nodes", "Shift+P")) canvas_.arrange();
        ImGui::EndMenu();
    }
    if (beginMenu("Add", "Add")) {
        if (menuItem("Add/Node…", "Node…", "Tab / Shift+A")) canvas_.openAddMenu();
        ImGui::EndMenu();
    }
    if (beginMenu("View", "View")) {
        if (menuItem("View/Frame selection", "Frame selection", "F")) canvas_.frameSelection();
        if (menuItem("View/Frame all", "Frame all", "Home")) canvas_.frameAll();
        if (menuItem("View/History", "History", nullptr)) showHistory_ = true;
        if (menuItem("View/Reset layout", "Reset layout")) resetLayout_ = true;
        if (beginMenu("View/UI scale", "UI scale")) {
            for (float s : kUiScales) {
                const std::string label = std::to_string(static_cast<int>(s * 100 + 0.5f)) + "%";
                if (menuItem("View/UI scale/" + label, label.c_str(), nullptr, s != uiScale_)) {
                    setUiScale(s);
                    if (Status saved = saveUiScale(s); !saved) log_.error("UI scale: " + locatedMessage(saved.error()));
                }
            }
            ImGui::EndMenu();
        }
        if (thumbnails_) {
            if (menuItem("View/Node previews", thumbnails_->enabled ? "Hide node previews" : "Show node previews")) thumbnails_->enabled = !thumbnails_->enabled;
            if (menuItem("View/Toggle node preview", "Toggle selected nodes' previews", "P", !canvas_.selection().empty())) toggleSelectedPreviews();
        }
        ImGui::EndMenu();
    }
    if (beginMenu("Help", "Help")) {
        if (menuItem("Help/Shortcuts", "Shortcuts", "F1")) showShortcuts_ = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

}  // namespace relevo::editor
