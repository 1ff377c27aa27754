// The add-node menu (Tab, Shift+A, right-click, or a link dropped on empty canvas): a filtered list
// by category; the new node is placed at the cursor and linked to the pending pin.
#include <GLFW/glfw3.h>

#include "app/editor/canvas_layout.h"
#include "app/editor/node_canvas.h"

namespace relevo::editor {
using namespace canvas;

void NodeCanvas::openAddMenu(std::optional<PinRef> pendingFrom, bool pendingIsOutput) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    addAt_ = toCanvas(mouse);
    addPending_.reset();
    if (pendingFrom) addPending_ = PinHit{*pendingFrom, !pendingIsOutput};
    addMenuRequested_ = true;
}

void NodeCanvas::addFromMenu(const std::string& type) {
    std::vector<std::unique_ptr<EditCommand>> steps;
    steps.push_back(makeAddNode(type, addAt_));
    std::string description = "Add " + findNodeDef(type)->title;
    if (addPending_) {
        // Connect the new node's first pin that takes the link, judged on the graph with it added.
        Graph preview = doc_.graph();
        const NodeId id = preview.addNode(type);
        const NodeDef* def = findNodeDef(type);
        std::optional<Link> link;
        for (const PinDef& pd : addPending_->input ? def->outputs : def->inputs) {
            const Link candidate = addPending_->input ? Link{{id, pd.name}, addPending_->pin} : Link{addPending_->pin, {id, pd.name}};
            if (!checkLink(preview, candidate.from, candidate.to)) {
                link = candidate;
                break;
            }
        }
        if (link) {
            steps.push_back(makeConnect(*link));
            description += " (linked)";
        } else {
            log_.error(def->title + " has no pin that can take the link; added unlinked");
        }
    }
    if (run(makeGroup(std::move(steps), description))) setSelection({doc_.lastCreated().begin(), doc_.lastCreated().end()});
    addPending_.reset();
}

void NodeCanvas::drawAddMenu() {
    if (addMenuRequested_) {
        addMenuRequested_ = false;
        addFilter_[0] = '\0';
        addHighlight_ = 0;
        ImGui::SetNextWindowPos(ImGui::GetIO().MousePos);
        ImGui::OpenPopup("Add node");
    }
    addMenuOpen_ = ImGui::BeginPopup("Add node");
    if (!addMenuOpen_) {
        addPending_.reset();
        return;
    }
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(220);
    const bool enter = ImGui::InputTextWithHint("##search", "search nodes…", addFilter_, sizeof addFilter_,
                                                ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    // Matches: exact type first, then prefix of type or title, then anywhere; the library's order within each.
    std::string filter = addFilter_;
    std::transform(filter.begin(), filter.end(), filter.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    bool hasOutput = false;
    for (const Node& n : doc_.graph().nodes) hasOutput |= n.type == kOutputNodeType;
    std::vector<std::pair<int, const NodeDef*>> matches;
    for (const NodeDef& def : nodeLibrary()) {
        if (def.type == kOutputNodeType && hasOutput) continue;
        std::string title = def.title;
        std::transform(title.begin(), title.end(), title.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        int rank = -1;
        if (filter.empty()) rank = static_cast<int>(def.category);
        else if (def.type == filter) rank = 0;
        else if (def.type.rfind(filter, 0) == 0 || title.rfind(filter, 0) == 0) rank = 1;
        else if (def.type.find(filter) != std::string::npos || title.find(filter) != std::string::npos) rank = 2;
        if (rank >= 0) matches.push_back({rank, &def});
    }
    std::stable_sort(matches.begin(), matches.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (ImGui::IsKeyPressed(GLFW_KEY_DOWN)) addHighlight_++;
    if (ImGui::IsKeyPressed(GLFW_KEY_UP)) addHighlight_--;
    addHighlight_ = std::clamp(addHighlight_, 0, std::max(0, static_cast<int>(matches.size()) - 1));
    std::string picked;
    if (enter && !matches.empty()) picked = matches[static_cast<std::size_t>(addHighlight_)].second->type;
    ImGui::BeginChild("##matches", {260, 300});
    int lastCategory = -1;
    for (std::size_t i = 0; i < matches.size(); ++i) {
        const NodeDef& def = *matches[i].second;
        if (filter.empty() && static_cast<int>(def.category) != lastCategory) {
            lastCategory = static_cast<int>(def.category);
            ImGui::TextDisabled("%s", std::string(categoryName(def.category)).c_str());
        }
        if (ImGui::Selectable(def.title.c_str(), static_cast<int>(i) == addHighlight_)) picked = def.type;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", def.type.c_str(), def.description.c_str());
    }
    ImGui::EndChild();
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
    if (!picked.empty()) {
        addFromMenu(picked);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}


}  // namespace relevo::editor
