// Edit → History and Help → Shortcuts.
#include "app/editor/tool_windows.h"

#include <imgui.h>

namespace relevo::editor {
namespace {

struct Shortcut {
    const char* keys;
    const char* action;
};
const Shortcut kShortcuts[] = {
    {"Tab (no group selected), Shift+A, right-click", "Add node (type to search, Enter to insert at the cursor)"},
    {"Drag pin → pin", "Link (a link into a connected input replaces it)"},
    {"Drag a link off an input", "Detach it; drop on empty canvas to add a linked node"},
    {"Click, Shift/Ctrl+click, drag box", "Select, add to selection, box select"},
    {"Drag a node", "Move the selection"},
    {"Ctrl+D, Shift+D", "Duplicate"},
    {"Ctrl+C / Ctrl+X / Ctrl+V", "Copy / cut / paste (JSON on the system clipboard)"},
    {"Delete, Backspace, X", "Delete selected nodes"},
    {"Ctrl+A", "Select all"},
    {"F", "Frame selection"},
    {"Home", "Frame all"},
    {"P", "Show or hide the selected nodes' previews"},
    {"M", "Mute or unmute the selected nodes (a muted node passes its first input of the same type through)"},
    {"Alt+click a link", "Bend the link through a reroute node there"},
    {"H", "Collapse the selected nodes to their title bar, or expand them"},
    {"Ctrl+J", "Put the selected nodes in a frame (drag its title to move it with its nodes; right-click it to rename, recolour, delete)"},
    {"Ctrl+G, Ctrl+Alt+G", "Group the selected nodes into one box with the group's inputs and outputs; ungroup"},
    {"Tab, double-click a group", "Open the selected group to edit inside it; Tab again: back to the material"},
    {"Ctrl+Shift+click a node", "Preview that node's value on the surface (again: the material)"},
    {"Shift+P", "Arrange the selected nodes (all when none is selected) in columns from the output"},
    {"Middle drag, Space+drag", "Pan"},
    {"Mouse wheel", "Zoom about the cursor"},
    {"Ctrl+Z", "Undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "Redo"},
    {"Ctrl+S", "Save"},
    {"Ctrl+Shift+S", "Save as"},
    {"Ctrl+O", "Open"},
    {"Ctrl+N", "New material"},
    {"F1", "This list"},
    {"Escape", "Cancel a drag / clear the selection"},
};

}  // namespace

void drawHistoryWindow(Document& doc, bool& open) {
    ImGui::SetNextWindowSize({360, 420}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("History", &open)) {
        const auto& stack = doc.stack();
        const auto steps = stack.history();
        if (ImGui::Selectable("(opened)", stack.position() == 0)) doc.jumpTo(0);
        for (std::size_t i = 0; i < steps.size(); ++i) {
            ImGui::PushID(static_cast<int>(i));
            const bool undone = i >= stack.position();
            if (undone) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
            if (ImGui::Selectable(steps[i].c_str(), stack.position() == i + 1)) doc.jumpTo(i + 1);
            if (undone) ImGui::PopStyleColor();
            ImGui::PopID();
        }
    }
    ImGui::End();
}

void drawShortcutsWindow(bool& open) {
    ImGui::SetNextWindowSize({600, 560}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Shortcuts", &open)) {
        // The keys column as wide as its widest entry, the action column the rest (and wrapping).
        if (ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit)) {
            ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthStretch);
            for (const Shortcut& s : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.keys);
                ImGui::TableNextColumn();
                ImGui::TextWrapped("%s", s.action);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace relevo::editor
