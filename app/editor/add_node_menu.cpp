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

std::optional<Link> NodeCanvas::pendingLink(const std::string& type) const {
    if (!addPending_) return std::nullopt;
    // The new node's first pin that takes the link, judged on the graph with it added.
    Graph preview = doc_.graph();
    const NodeId id = preview.addNode(type);
    const NodeDef* def = findNodeDef(type);
    for (const PinDef& pd : addPending_->input ? def->outputs : def->inputs) {
        const Link candidate = addPending_->input ? Link{{id, pd.name}, addPending_->pin} : Link{addPending_->pin, {id, pd.name}};
        if (linkRefusal(preview, candidate.from, candidate.to)) return candidate;
    }
    return std::nullopt;
}

CanvasPoint NodeCanvas::freePlace(const std::string& type, CanvasPoint at) const {
    // The new node's rectangle: inside the view, then moved down past the nodes it would cover.
    const NodeDef* def = findNodeDef(type);
    Node probe;
    probe.type = type;
    const double h = nodeHeight(doc_.graph(), probe, *def);
    const CanvasPoint lo = toCanvas(regionMin_), hi = toCanvas(regionMax_);
    const double margin = 8.0 / zoom_;
    auto inside = [&](CanvasPoint p) {
        p[0] = std::clamp(p[0], lo[0] + margin, std::max(lo[0] + margin, hi[0] - kNodeWidth - margin));
        p[1] = std::clamp(p[1], lo[1] + margin, std::max(lo[1] + margin, hi[1] - h - margin));
        return p;
    };
    const std::vector<ShownBox> boxes = shownBoxes();  // what this level draws
    auto overlaps = [&](CanvasPoint p) {
        for (const ShownBox& box : boxes) {
            const auto& q = box.rect;
            if (p[0] < q[2] + 10 && q[0] < p[0] + kNodeWidth + 10 && p[1] < q[3] + 10 && q[1] < p[1] + h + 10) return true;
        }
        return false;
    };
    CanvasPoint p = inside(at);
    // Down the column first, then the next columns to the right; the cursor's place when all is full.
    for (int column = 0; column < 6; ++column)
        for (int step = 0; step < 40; ++step) {
            const CanvasPoint c = inside({at[0] + column * (kNodeWidth + 20), at[1] + step * 20.0});
            if (!overlaps(c)) return c;
        }
    return p;
}

void NodeCanvas::addFromMenu(const std::string& type) {
    std::vector<std::unique_ptr<EditCommand>> steps;
    steps.push_back(makeAddNode(type, freePlace(type, addAt_)));
    std::string description = "Add " + findNodeDef(type)->title;
    if (addPending_) {
        const NodeDef* def = findNodeDef(type);
        const std::optional<Link> link = pendingLink(type);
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
        if (addPending_ && !pendingLink(def.type)) continue;  // from a pin: only types that can take its link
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
        if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
            ImGui::TextUnformatted(def.type.c_str());
            ImGui::TextUnformatted(def.description.c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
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
