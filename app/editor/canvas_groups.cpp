// The canvas's node groups: a group's box at the top level (its pins stand for its nodes' pins, so
// links drawn to them are the real links), the opened group with its input and output sides, and the
// actions that make, open, close, rename and dissolve groups.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/editor/canvas_layout.h"
#include "app/editor/node_canvas.h"
#include "core/edit_command_support.h"

namespace relevo::editor {
using namespace canvas;
namespace {

constexpr double kSideGap = 70.0;  // between an opened group's nodes and its input and output sides

double boxHeightFor(std::size_t rows) { return kTitleHeight + double(rows) * kRowHeight + 6.0; }

// "Add #8 · a": which node's pin a group's pin is.
std::string pinLabel(const Graph& graph, const PinRef& pin) {
    const Node* n = graph.findNode(pin.node);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    return (def ? def->title : std::string("?")) + " #" + std::to_string(pin.node) + " · " + pin.pin;
}

}  // namespace

const NodeCanvas::GroupView& NodeCanvas::groupView() const {
    GroupView& v = groupView_;
    if (v.revision == doc_.revision() && v.epoch == groupViewEpoch_ && v.open == openGroup_) return v;
    v = GroupView{};
    v.revision = doc_.revision();
    v.epoch = groupViewEpoch_;
    v.open = openGroup_;
    const Graph& graph = doc_.graph();
    const auto& groups = doc_.preset().editor.groups;
    for (std::size_t i = 0; i < groups.size(); ++i)
        for (NodeId id : groups[i].nodes) v.groupOf[id] = i;
    // The rectangle of a group's nodes as they lie (inside it, they are drawn where they are).
    auto extent = [&](const NodeGroup& g) {
        std::array<double, 4> r{1e300, 1e300, -1e300, -1e300};
        for (NodeId id : g.nodes) {
            const Node* n = graph.findNode(id);
            const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
            if (!def) continue;
            const CanvasPoint p = nodePosition(id);
            r = {std::min(r[0], p[0]), std::min(r[1], p[1]), std::max(r[2], p[0] + nodeWidth(*n)), std::max(r[3], p[1] + boxHeight(*n, *def))};
        }
        return r;
    };
    if (!openGroup_) {
        // Each group's box at the centre of where its nodes lie: moving the nodes (the selected box)
        // moves it, and it sits where the nodes it stands for were.
        for (std::size_t i = 0; i < groups.size(); ++i) {
            const std::array<double, 4> r = extent(groups[i]);
            if (r[0] > r[2]) continue;
            const GroupPins pins = groupPins(graph, groups[i]);
            // Room for the preview of its first output's node, as a node has for its own.
            const double h = boxHeightFor(pins.inputs.size() + pins.outputs.size()) + (pins.outputs.empty() ? 0.0 : thumbnailSpace(pins.outputs[0].node));
            const double x = std::round((r[0] + r[2] - kNodeWidth) * 0.5), y = std::round((r[1] + r[3] - h) * 0.5);
            GroupView::Box box{i, {x, y, x + kNodeWidth, y + h}, pins.inputs, pins.outputs};
            for (std::size_t k = 0; k < pins.outputs.size(); ++k)
                v.pins[{pins.outputs[k], false}] = {box.rect[2], y + kTitleHeight + (double(k) + 0.5) * kRowHeight};
            for (std::size_t k = 0; k < pins.inputs.size(); ++k)
                v.pins[{pins.inputs[k], true}] = {box.rect[0], y + kTitleHeight + (double(pins.outputs.size() + k) + 0.5) * kRowHeight};
            v.boxes.push_back(std::move(box));
        }
    } else if (*openGroup_ < groups.size()) {
        const std::array<double, 4> r = extent(groups[*openGroup_]);
        const GroupPins pins = groupPins(graph, groups[*openGroup_]);
        if (r[0] <= r[2]) {
            GroupView::Box in{*openGroup_, {r[0] - kSideGap - kNodeWidth, r[1], r[0] - kSideGap, r[1] + boxHeightFor(pins.inputs.size())}, pins.inputs, {}};
            GroupView::Box out{*openGroup_, {r[2] + kSideGap, r[1], r[2] + kSideGap + kNodeWidth, r[1] + boxHeightFor(pins.outputs.size())}, {}, pins.outputs};
            for (std::size_t k = 0; k < pins.inputs.size(); ++k)
                v.pins[{pins.inputs[k], true}] = {in.rect[2], r[1] + kTitleHeight + (double(k) + 0.5) * kRowHeight};
            for (std::size_t k = 0; k < pins.outputs.size(); ++k)
                v.pins[{pins.outputs[k], false}] = {out.rect[0], r[1] + kTitleHeight + (double(k) + 0.5) * kRowHeight};
            v.boxes.push_back(std::move(in));
            v.boxes.push_back(std::move(out));
        }
    }
    return v;
}

bool NodeCanvas::shown(NodeId node) const {
    const GroupView& v = groupView();
    const auto it = v.groupOf.find(node);
    if (!openGroup_) return it == v.groupOf.end();
    return it != v.groupOf.end() && it->second == *openGroup_;
}

std::vector<NodeCanvas::ShownBox> NodeCanvas::shownBoxes() const {
    std::vector<ShownBox> out;
    for (const Node& n : doc_.graph().nodes) {
        const NodeDef* def = findNodeDef(n.type);
        if (!def || !shown(n.id)) continue;
        const CanvasPoint p = nodePosition(n.id);
        out.push_back({n.id, std::nullopt, {p[0], p[1], p[0] + nodeWidth(n), p[1] + boxHeight(n, *def)}});
    }
    if (!openGroup_)
        for (const GroupView::Box& b : groupView().boxes) out.push_back({0, b.group, b.rect});
    return out;
}

std::set<NodeId> NodeCanvas::boxNodes(const ShownBox& box) const {
    if (!box.group) return {box.node};
    const auto& groups = doc_.preset().editor.groups;
    return *box.group < groups.size() ? groups[*box.group].nodes : std::set<NodeId>{};
}

std::optional<std::pair<ImVec2, ImVec2>> NodeCanvas::linkEnds(const Link& link) const {
    const GroupView& v = groupView();
    const bool from = shown(link.from.node), to = shown(link.to.node);
    std::optional<ImVec2> a, b;
    if (!openGroup_) {
        const auto gf = v.groupOf.find(link.from.node), gt = v.groupOf.find(link.to.node);
        if (!from && !to && gf != v.groupOf.end() && gt != v.groupOf.end() && gf->second == gt->second) return std::nullopt;  // inside one group
        a = pinScreen(link.from, false);
        b = pinScreen(link.to, true);
    } else {
        auto side = [&](const PinRef& pin, bool input) -> std::optional<ImVec2> {
            const auto it = v.pins.find({pin, input});
            return it == v.pins.end() ? std::nullopt : std::optional<ImVec2>(toScreen(it->second));
        };
        if (!from && !to) return std::nullopt;
        a = from ? pinScreen(link.from, false) : side(link.to, true);  // from outside: the input side
        b = to ? pinScreen(link.to, true) : side(link.from, false);    // to outside: the output side
    }
    if (!a || !b) return std::nullopt;
    return std::pair{*a, *b};
}

std::optional<std::size_t> NodeCanvas::groupAt(ImVec2 screen) const {
    if (openGroup_) return std::nullopt;
    const CanvasPoint c = toCanvas(screen);
    const auto& boxes = groupView().boxes;
    for (auto it = boxes.rbegin(); it != boxes.rend(); ++it)
        if (c[0] >= it->rect[0] && c[0] <= it->rect[2] && c[1] >= it->rect[1] && c[1] <= it->rect[3]) return it->group;
    return std::nullopt;
}

std::optional<std::pair<ImVec2, ImVec2>> NodeCanvas::groupScreenRect(std::size_t index) const {
    if (openGroup_) return std::nullopt;
    for (const GroupView::Box& b : groupView().boxes)
        if (b.group == index) return std::pair{toScreen({b.rect[0], b.rect[1]}), toScreen({b.rect[2], b.rect[3]})};
    return std::nullopt;
}

std::optional<ImVec2> NodeCanvas::groupSideScreen(bool input) const {
    const auto& boxes = groupView().boxes;
    if (!openGroup_ || boxes.size() != 2) return std::nullopt;
    const auto& r = boxes[input ? 0 : 1].rect;
    return toScreen({(r[0] + r[2]) * 0.5, (r[1] + r[3]) * 0.5});
}

std::optional<std::size_t> NodeCanvas::selectedGroup() const {
    if (openGroup_ || selection_.empty()) return std::nullopt;
    std::optional<std::size_t> found;
    const auto& groups = doc_.preset().editor.groups;
    for (std::size_t i = 0; i < groups.size(); ++i)
        if (std::all_of(groups[i].nodes.begin(), groups[i].nodes.end(), [&](NodeId id) { return selection_.count(id) > 0; })) {
            if (found) return std::nullopt;
            found = i;
        }
    return found;
}

// [SECTION] Actions
void NodeCanvas::groupSelection() {
    if (openGroup_) return refuse("groups do not nest: close this group first (Tab)");
    const Preset& p = doc_.preset();
    auto group = makeNodeGroup(p, selection_, "Group " + std::to_string(p.editor.groups.size() + 1));
    if (!group) return refuse(group.error().message);
    std::vector<NodeGroup> groups = p.editor.groups;
    groups.push_back(std::move(*group));
    run(makeSetNodeGroups(std::move(groups), "Group " + countNodes(selection_.size())));
}

void NodeCanvas::ungroupSelection() {
    std::vector<NodeGroup> groups = doc_.preset().editor.groups;
    std::set<std::size_t> dissolve;
    if (openGroup_) dissolve.insert(*openGroup_);
    else
        for (std::size_t i = 0; i < groups.size(); ++i)
            if (std::all_of(groups[i].nodes.begin(), groups[i].nodes.end(), [&](NodeId id) { return selection_.count(id) > 0; })) dissolve.insert(i);
    if (dissolve.empty()) return refuse("select a group to ungroup");
    for (auto it = dissolve.rbegin(); it != dissolve.rend(); ++it) groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(*it));
    closeGroup();
    run(makeSetNodeGroups(std::move(groups), dissolve.size() == 1 ? "Ungroup" : "Ungroup " + std::to_string(dissolve.size()) + " groups"));
}

void NodeCanvas::openGroup(std::size_t index) {
    if (openGroup_ || index >= doc_.preset().editor.groups.size()) return;
    outerPan_ = pan_;
    outerZoom_ = zoom_;
    openGroup_ = index;
    selection_.clear();
    frameAll();
}

void NodeCanvas::closeGroup() {
    if (!openGroup_) return;
    const std::size_t was = *openGroup_;
    openGroup_.reset();
    pan_ = outerPan_;
    zoom_ = outerZoom_;
    const auto& groups = doc_.preset().editor.groups;
    selection_ = was < groups.size() ? groups[was].nodes : std::set<NodeId>{};  // the box stays selected
}

bool NodeCanvas::exposeOnGroupSide(ImVec2 mouse) {
    if (!openGroup_ || detaching_) return false;  // a link picked up off an input and dropped: detached as anywhere
    const GroupView& v = groupView();
    const CanvasPoint c = toCanvas(mouse);
    for (std::size_t k = 0; k < v.boxes.size(); ++k) {
        const auto& r = v.boxes[k].rect;
        if (c[0] < r[0] || c[0] > r[2] || c[1] < r[1] || c[1] > r[3]) continue;
        const PinRef pin = linkFrom_.pin;  // the pin the drag started from
        const bool input = linkFrom_.input;
        if (input != (k == 0)) {
            refuse(input ? "an input joins the group's input side" : "an output joins the group's output side");
            return true;
        }
        std::vector<NodeGroup> groups = doc_.preset().editor.groups;
        auto& pins = input ? groups[*openGroup_].inputs : groups[*openGroup_].outputs;
        if (std::find(pins.begin(), pins.end(), pin) == pins.end()) {
            pins.push_back(pin);
            run(makeSetNodeGroups(std::move(groups), std::string("Expose ") + (input ? "input " : "output ") + std::to_string(pin.node) + "." + pin.pin));
        }
        return true;
    }
    return false;
}

// [SECTION] Drawing
void NodeCanvas::drawGroups(ImDrawList* dl) {
    const GroupView& v = groupView();
    const auto& groups = doc_.preset().editor.groups;
    ImFont* font = ImGui::GetFont();
    const float baseSize = ImGui::GetFontSize();
    const float textSize = std::clamp(baseSize * f(zoom_), 9.0f, baseSize * 2.5f);
    const bool showRows = baseSize * zoom_ >= 9.0;
    const float pad = f(6 * zoom_), pinR = std::max(3.0f, f(kPinRadius * zoom_)), rounding = f(5 * zoom_);
    const std::optional<std::size_t> selected = selectedGroup();
    for (std::size_t k = 0; k < v.boxes.size(); ++k) {
        const GroupView::Box& box = v.boxes[k];
        if (box.group >= groups.size()) continue;
        const ImVec2 a = toScreen({box.rect[0], box.rect[1]}), b = toScreen({box.rect[2], box.rect[3]});
        if (b.x < regionMin_.x || a.x > regionMax_.x || b.y < regionMin_.y || a.y > regionMax_.y) continue;
        const bool side = openGroup_.has_value();  // an opened group's input or output side
        dl->AddRectFilled(a, b, side ? IM_COL32(44, 50, 46, 230) : IM_COL32(52, 58, 54, 240), rounding);
        const ImVec2 titleMax{b.x, a.y + f(kTitleHeight * zoom_)};
        dl->AddRectFilled(a, titleMax, IM_COL32(60, 110, 80, 255), rounding, ImDrawFlags_RoundCornersTop);
        const bool isSelected = !side && selected == box.group;
        dl->AddRect(a, b, isSelected ? IM_COL32(255, 200, 80, 255) : IM_COL32(20, 20, 24, 255), rounding, 0, isSelected ? 2.5f : 1.5f);
        if (!side && !box.outputs.empty() && thumbnail && thumbnailSpace(box.outputs[0].node) > 0)
            if (const auto t = thumbnail(box.outputs[0].node)) {
                const double x0 = box.rect[0] + (kNodeWidth - kThumbnailSide) * 0.5, y0 = box.rect[3] - kThumbnailPad - kThumbnailSide;
                drawThumbnailAt(dl, *t, toScreen({x0, y0}), toScreen({x0 + kThumbnailSide, y0 + kThumbnailSide}));
            }
        const std::string title = side ? (k == 0 ? "Group input" : "Group output") : groups[box.group].name + "  (group)";
        dl->PushClipRect(a, {titleMax.x - f(4 * zoom_), titleMax.y}, true);
        dl->AddText(font, textSize, {a.x + pad, a.y + (titleMax.y - a.y - textSize) * 0.5f}, IM_COL32(240, 240, 240, 255), title.c_str());
        dl->PopClipRect();
        for (int input = 0; input < 2; ++input)
            for (const PinRef& pin : input ? box.inputs : box.outputs) {
                // An opened group's input side shows its inputs as pins on its right edge, and so on.
                const bool onLeft = side ? !input : input;
                const auto at = v.pins.find({pin, input == 1});
                if (at == v.pins.end()) continue;
                const ImVec2 c = toScreen(at->second);
                dl->AddCircleFilled(c, pinR, IM_COL32(180, 200, 185, 255));
                if (!showRows) continue;
                const std::string label = pinLabel(doc_.graph(), pin);
                const float w = font->CalcTextSizeA(textSize, 1e9f, 0, label.c_str()).x;
                dl->PushClipRect({a.x + 2, c.y - textSize}, {b.x - 2, c.y + textSize}, true);
                dl->AddText(font, textSize, {onLeft ? c.x + pinR + pad : c.x - pinR - pad - w, c.y - textSize * 0.5f}, IM_COL32(210, 215, 210, 255),
                            label.c_str());
                dl->PopClipRect();
            }
    }
    if (openGroup_ && *openGroup_ < groups.size()) {
        // Where the canvas is: the group's name, and how to get back.
        const std::string crumb = "Material  >  " + groups[*openGroup_].name + "    (Tab: back to the material)";
        dl->AddRectFilled(regionMin_, {regionMin_.x + font->CalcTextSizeA(baseSize, 1e9f, 0, crumb.c_str()).x + 16, regionMin_.y + baseSize + 10},
                          IM_COL32(40, 70, 55, 230));
        dl->AddText({regionMin_.x + 8, regionMin_.y + 5}, IM_COL32(235, 240, 235, 255), crumb.c_str());
    }
}

// Right-click on a group's box: open it, rename it, dissolve it.
void NodeCanvas::groupMenu() {
    if (!ImGui::BeginPopup("##groupmenu")) return;
    std::vector<NodeGroup> groups = doc_.preset().editor.groups;
    if (menuGroup_ >= groups.size() || openGroup_) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    if (ImGui::MenuItem("Open group", "Tab")) openGroup(menuGroup_);
    if (ImGui::InputText("name", groupName_, sizeof groupName_, ImGuiInputTextFlags_EnterReturnsTrue)) {
        if (*groupName_) {
            groups[menuGroup_].name = groupName_;
            run(makeSetNodeGroups(groups, "Rename group"));
        } else {
            refuse("a group needs a name");
        }
    }
    if (ImGui::MenuItem("Ungroup", "Ctrl+Alt+G")) {
        selection_ = groups[menuGroup_].nodes;
        ungroupSelection();
    }
    ImGui::EndPopup();
}

}  // namespace relevo::editor
