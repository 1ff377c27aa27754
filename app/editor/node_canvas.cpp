// The node canvas: drawing, hit testing, and the mouse/keyboard handlers that turn gestures into
// commands (link, move, select, add, copy/paste, delete). Index: [SECTION] Geometry, Drawing, Input,
// Actions, Add-node menu.
#include "app/editor/node_canvas.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/editor/param_widgets.h"
#include "core/node_def.h"

namespace relevo::editor {
namespace {

constexpr double kNodeWidth = 180.0;
constexpr double kTitleHeight = 24.0;
constexpr double kRowHeight = 20.0;
constexpr double kPinRadius = 5.0;
constexpr double kGridStep = 32.0;
constexpr double kMinZoom = 0.2, kMaxZoom = 3.0;

float f(double x) { return static_cast<float>(x); }
ImVec2 add(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 sub(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
float length(ImVec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

// Rows as Blender lays them out: the outputs, then the inputs (each with room for its inline value),
// then the parameters that are not inputs' values.
std::size_t shownParamCount(const Graph& graph, const Node& node, const NodeDef& def) {
    return static_cast<std::size_t>(std::count_if(def.params.begin(), def.params.end(), [&](const ParamDef& p) {
        return !p.inputValue && paramInUse(graph, node, def, p);
    }));
}
double nodeHeight(const Graph& graph, const Node& node, const NodeDef& def) {
    const std::size_t rows = def.inputs.size() + def.outputs.size() + shownParamCount(graph, node, def);
    return kTitleHeight + double(rows) * kRowHeight + 6.0;
}

std::string formatParam(const ParamDef& def, const ParamValue& v) {
    char buf[96];
    switch (def.type) {
        case ParamType::Float: std::snprintf(buf, sizeof buf, "%.4g", v.number[0]); break;
        case ParamType::Int: std::snprintf(buf, sizeof buf, "%d", v.asInt()); break;
        case ParamType::Vec2: std::snprintf(buf, sizeof buf, "%.3g, %.3g", v.number[0], v.number[1]); break;
        case ParamType::Vec3:
        case ParamType::Color:
            std::snprintf(buf, sizeof buf, "%.3g, %.3g, %.3g", v.number[0], v.number[1], v.number[2]);
            break;
        case ParamType::Enum: {
            const auto i = static_cast<std::size_t>(v.asInt());
            return i < def.enumNames.size() ? def.enumNames[i] : "?";
        }
        case ParamType::String: return v.text.size() > 18 ? "…" + v.text.substr(v.text.size() - 17) : v.text;
    }
    return buf;
}

double now() { return ImGui::GetTime(); }

bool keyPressed(int key) { return ImGui::IsKeyPressed(key, false); }

}  // namespace

ImU32 pinColor(PinType type) {
    switch (type) {
        case PinType::Float: return IM_COL32(160, 170, 190, 255);
        case PinType::Vec2: return IM_COL32(110, 200, 120, 255);
        case PinType::Vec3: return IM_COL32(235, 190, 70, 255);
        case PinType::Generic: return IM_COL32(180, 120, 230, 255);
    }
    return IM_COL32_WHITE;
}

NodeCanvas::NodeCanvas(Document& document, EditorLog& log) : doc_(document), log_(log) { resetView(); }

void NodeCanvas::resetView() {
    pan_ = doc_.preset().editor.pan;
    zoom_ = std::clamp(doc_.preset().editor.zoom, kMinZoom, kMaxZoom);
    selection_.clear();
    firstFrame_ = true;
}

// [SECTION] Geometry
ImVec2 NodeCanvas::toScreen(CanvasPoint p) const {
    return {regionMin_.x + f((p[0] - pan_[0]) * zoom_), regionMin_.y + f((p[1] - pan_[1]) * zoom_)};
}

CanvasPoint NodeCanvas::toCanvas(ImVec2 s) const {
    return {pan_[0] + double(s.x - regionMin_.x) / zoom_, pan_[1] + double(s.y - regionMin_.y) / zoom_};
}

void NodeCanvas::updateAutoLayout() {
    if (layoutRevision_ == doc_.revision()) return;
    layoutRevision_ = doc_.revision();
    autoPositions_.clear();
    const Graph& g = doc_.graph();
    // Columns by longest path from the sources; only nodes without a saved position use them.
    std::map<NodeId, int> column;
    for (const Node& n : g.nodes) column[n.id] = 0;
    for (std::size_t pass = 0; pass < g.nodes.size(); ++pass) {
        bool moved = false;
        for (const Link& l : g.links)
            if (column.count(l.from.node) && column.count(l.to.node) && column[l.to.node] < column[l.from.node] + 1 &&
                column[l.from.node] < 64) {
                column[l.to.node] = column[l.from.node] + 1;
                moved = true;
            }
        if (!moved) break;
    }
    std::map<int, int> rows;
    for (const Node& n : g.nodes) {
        if (doc_.preset().editor.nodePositions.count(n.id)) continue;
        const int c = column[n.id];
        autoPositions_[n.id] = {40.0 + c * 230.0, 40.0 + rows[c]++ * 170.0};
    }
}

CanvasPoint NodeCanvas::nodePosition(NodeId id) const {
    const auto& positions = doc_.preset().editor.nodePositions;
    if (auto it = positions.find(id); it != positions.end()) return it->second;
    if (auto it = autoPositions_.find(id); it != autoPositions_.end()) return it->second;
    return {0, 0};
}

std::optional<ImVec2> NodeCanvas::pinScreen(const PinRef& pin, bool input) const {
    const Node* n = doc_.graph().findNode(pin.node);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    if (!def) return std::nullopt;
    const int i = input ? def->inputIndex(pin.pin) : def->outputIndex(pin.pin);
    if (i < 0) return std::nullopt;
    const CanvasPoint p = nodePosition(pin.node);
    const int row = input ? static_cast<int>(def->outputs.size()) + i : i;  // nodeHeight's rows
    return toScreen({p[0] + (input ? 0.0 : kNodeWidth), p[1] + kTitleHeight + (row + 0.5) * kRowHeight});
}

std::optional<ImVec2> NodeCanvas::nodeTitleScreen(NodeId node) const {
    if (!doc_.graph().findNode(node)) return std::nullopt;
    const CanvasPoint p = nodePosition(node);
    return toScreen({p[0] + kNodeWidth * 0.4, p[1] + kTitleHeight * 0.5});
}

std::optional<NodeCanvas::PinHit> NodeCanvas::pinAt(ImVec2 s) const {
    const float radius = std::max(8.0f, f(kPinRadius * zoom_ * 1.8));
    std::optional<PinHit> best;
    float bestDistance = radius;
    for (const Node& n : doc_.graph().nodes) {
        const NodeDef* def = findNodeDef(n.type);
        if (!def) continue;
        for (int side = 0; side < 2; ++side) {
            const auto& pins = side == 0 ? def->inputs : def->outputs;
            for (const PinDef& pd : pins) {
                const PinRef ref{n.id, pd.name};
                const auto at = pinScreen(ref, side == 0);
                const float d = at ? length(sub(*at, s)) : 1e9f;
                if (d < bestDistance) {
                    bestDistance = d;
                    best = PinHit{ref, side == 0};
                }
            }
        }
    }
    return best;
}

std::optional<NodeId> NodeCanvas::nodeAt(ImVec2 s) const {
    const auto& nodes = doc_.graph().nodes;
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
        const NodeDef* def = findNodeDef(it->type);
        if (!def) continue;
        const CanvasPoint c = toCanvas(s), p = nodePosition(it->id);
        if (c[0] >= p[0] && c[0] <= p[0] + kNodeWidth && c[1] >= p[1] && c[1] <= p[1] + nodeHeight(doc_.graph(), *it, *def)) return it->id;
    }
    return std::nullopt;
}

PinType NodeCanvas::shownType(const Node& node, const PinDef& pin) const {
    if (pin.type != PinType::Generic) return pin.type;
    const ValidatedGraph& v = const_cast<Document&>(doc_).validated();
    auto it = v.genericTypes.find(node.id);
    return it == v.genericTypes.end() ? PinType::Generic : it->second;
}

// [SECTION] Drawing
void NodeCanvas::draw(const NodeBadges& badges) {
    updateAutoLayout();
    regionMin_ = ImGui::GetCursorScreenPos();
    ImVec2 size = ImGui::GetContentRegionAvail();
    size.x = std::max(size.x, 50.0f);
    size.y = std::max(size.y, 50.0f);
    regionMax_ = add(regionMin_, size);
    if (firstFrame_) {
        firstFrame_ = false;
        if (!autoPositions_.empty()) frameAll();
    }

    ImGui::InvisibleButton("##canvas", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    ImGui::SetItemAllowOverlap();  // the nodes' inline value widgets lie over it
    hovered_ = ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem);
    inlineHovered_ = false;  // drawNode sets it for this frame's widgets

    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(regionMin_, regionMax_, true);
    dl->AddRectFilled(regionMin_, regionMax_, IM_COL32(30, 31, 36, 255));
    drawGrid(dl);
    drawLinks(dl);
    for (const Node& n : doc_.graph().nodes) drawNode(dl, n, badges);

    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (drag_ == Drag::Link) {
        const auto fixed = pinScreen(linkFrom_.pin, linkFrom_.input);
        if (fixed) {
            const ImVec2 a = linkFrom_.input ? mouse : *fixed, b = linkFrom_.input ? *fixed : mouse;
            const float dx = std::max(30.0f, std::abs(b.x - a.x) * 0.5f);
            const ImU32 col = linkProblem_ ? IM_COL32(230, 80, 70, 255) : IM_COL32(230, 230, 230, 255);
            dl->AddBezierCubic(a, add(a, {dx, 0}), sub(b, {dx, 0}), b, col, 2.5f);
        }
    }
    if (drag_ == Drag::Box) {
        dl->AddRectFilled(dragStart_, mouse, IM_COL32(90, 140, 230, 40));
        dl->AddRect(dragStart_, mouse, IM_COL32(90, 140, 230, 200));
    }
    dl->PopClipRect();

    handleMouse();
    handleKeys();
    drawAddMenu();

    // The reason a link is or was refused, at the cursor.
    if (drag_ == Drag::Link && linkProblem_) ImGui::SetTooltip("cannot link: %s", linkProblem_->c_str());
    else if (!refusal_.empty() && now() < refusalUntil_) ImGui::SetTooltip("%s", refusal_.c_str());
}

void NodeCanvas::drawGrid(ImDrawList* dl) const {
    if (kGridStep * zoom_ < 6) return;
    const CanvasPoint lo = toCanvas(regionMin_), hi = toCanvas(regionMax_);
    for (long i = static_cast<long>(std::floor(lo[0] / kGridStep)); double(i) * kGridStep <= hi[0]; ++i) {
        const float x = toScreen({double(i) * kGridStep, 0}).x;
        dl->AddLine({x, regionMin_.y}, {x, regionMax_.y}, i % 4 == 0 ? IM_COL32(60, 62, 70, 255) : IM_COL32(42, 44, 50, 255));
    }
    for (long i = static_cast<long>(std::floor(lo[1] / kGridStep)); double(i) * kGridStep <= hi[1]; ++i) {
        const float y = toScreen({0, double(i) * kGridStep}).y;
        dl->AddLine({regionMin_.x, y}, {regionMax_.x, y}, i % 4 == 0 ? IM_COL32(60, 62, 70, 255) : IM_COL32(42, 44, 50, 255));
    }
}

void NodeCanvas::drawLinks(ImDrawList* dl) const {
    for (const Link& l : doc_.graph().links) {
        if (drag_ == Drag::Link && detaching_ && l.to == *detaching_) continue;  // picked up by the mouse
        const auto a = pinScreen(l.from, false), b = pinScreen(l.to, true);
        if (!a || !b) continue;
        const Node* from = doc_.graph().findNode(l.from.node);
        const NodeDef* def = from ? findNodeDef(from->type) : nullptr;
        const int oi = def ? def->outputIndex(l.from.pin) : -1;
        const ImU32 col = oi >= 0 ? pinColor(shownType(*from, def->outputs[static_cast<std::size_t>(oi)])) : IM_COL32_WHITE;
        const float dx = std::max(f(30 * zoom_), std::abs(b->x - a->x) * 0.5f);
        dl->AddBezierCubic(*a, add(*a, {dx, 0}), sub(*b, {dx, 0}), *b, col, std::max(1.5f, f(2.5 * zoom_)));
    }
}

void NodeCanvas::drawNode(ImDrawList* dl, const Node& node, const NodeBadges& badges) {
    const NodeDef* def = findNodeDef(node.type);
    if (!def) return;
    const CanvasPoint p = nodePosition(node.id);
    const ImVec2 a = toScreen(p), b = toScreen({p[0] + kNodeWidth, p[1] + nodeHeight(doc_.graph(), node, *def)});
    if (b.x < regionMin_.x || a.x > regionMax_.x || b.y < regionMin_.y || a.y > regionMax_.y) return;
    const float rounding = f(5 * zoom_);
    const bool selected = selection_.count(node.id) > 0;
    const bool hasBadge = badges.count(node.id) > 0;
    dl->AddRectFilled(a, b, IM_COL32(52, 54, 62, 240), rounding);
    if (thumbnail)
        if (const auto texture = thumbnail(node.id)) {
            // Under the node, outside its body, so pins and rows keep their places.
            const float side = f(kNodeWidth * zoom_ * 0.45);
            const ImVec2 t0{a.x, b.y + f(3 * zoom_)}, t1{a.x + side, b.y + f(3 * zoom_) + side};
            dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(*texture)), t0, t1);
            dl->AddRect(t0, t1, IM_COL32(20, 20, 24, 255));
        }
    const ImVec2 titleMax{b.x, a.y + f(kTitleHeight * zoom_)};
    const ImU32 titleCol = def->category == NodeCategory::Noise    ? IM_COL32(70, 95, 140, 255)
                           : def->category == NodeCategory::Texture ? IM_COL32(120, 90, 50, 255)
                           : def->category == NodeCategory::Color  ? IM_COL32(110, 80, 120, 255)
                           : def->category == NodeCategory::Output ? IM_COL32(140, 70, 70, 255)
                           : def->category == NodeCategory::Input  ? IM_COL32(80, 120, 80, 255)
                                                                   : IM_COL32(85, 85, 100, 255);
    dl->AddRectFilled(a, titleMax, titleCol, rounding, ImDrawFlags_RoundCornersTop);
    dl->AddRect(a, b, selected ? IM_COL32(255, 200, 80, 255) : (hasBadge ? IM_COL32(220, 70, 60, 255) : IM_COL32(20, 20, 24, 255)),
                rounding, 0, selected ? 2.5f : 1.5f);

    // Text scales with the zoom but never below a readable size; when the nodes get too small for
    // it, parameters are hidden first and titles last.
    ImFont* font = ImGui::GetFont();
    const float baseSize = ImGui::GetFontSize();
    const float textSize = std::clamp(baseSize * f(zoom_), 9.0f, baseSize * 2.5f);
    const bool showTitle = baseSize * zoom_ >= 5.0;
    const bool showRows = baseSize * zoom_ >= 8.0;
    const float pad = f(6 * zoom_);
    if (showTitle) {
        const std::string title = def->title + "  #" + std::to_string(node.id);
        dl->AddText(font, textSize, {a.x + pad, a.y + (titleMax.y - a.y - textSize) * 0.5f}, IM_COL32(240, 240, 240, 255),
                    title.c_str());
    }
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (hasBadge) {
        const ImVec2 c{titleMax.x - f(12 * zoom_), (a.y + titleMax.y) * 0.5f};
        const float r = f(7 * zoom_);
        dl->AddCircleFilled(c, r, IM_COL32(220, 60, 50, 255));
        if (showTitle) dl->AddText(font, textSize, {c.x - textSize * 0.15f, c.y - textSize * 0.5f}, IM_COL32_WHITE, "!");
        if (hovered_ && length(sub(mouse, c)) <= std::max(r, 8.0f) && drag_ == Drag::None) {
            ImGui::BeginTooltip();
            for (const std::string& m : badges.at(node.id)) ImGui::TextUnformatted(m.c_str());
            ImGui::EndTooltip();
        }
    }
    const float pinR = std::max(3.0f, f(kPinRadius * zoom_));
    for (int side = 0; side < 2; ++side) {
        const auto& pins = side == 0 ? def->inputs : def->outputs;
        for (const PinDef& pd : pins) {
            const PinRef ref{node.id, pd.name};
            const auto at = pinScreen(ref, side == 0);
            if (!at) continue;
            bool linked = false;
            for (const Link& l : doc_.graph().links) linked |= side == 0 ? l.to == ref : l.from == ref;
            const ImU32 col = pinColor(shownType(node, pd));
            if (linked) dl->AddCircleFilled(*at, pinR, col);
            else {
                dl->AddCircleFilled(*at, pinR, IM_COL32(30, 30, 34, 255));
                dl->AddCircle(*at, pinR, col, 0, 2.0f);
            }
            if (showRows) {
                const float y = at->y - textSize * 0.5f;
                const bool inlineValue = side == 0 && !linked && pd.valueParam >= 0;
                const std::string label = pd.name + (pd.fallback == InputDefault::Required || side == 1 || inlineValue ? "" : " ·");
                if (side == 0) dl->AddText(font, textSize, {at->x + pinR + pad, y}, IM_COL32(210, 210, 215, 255), label.c_str());
                if (inlineValue) {
                    const float x0 = at->x + pinR + 2 * pad + font->CalcTextSizeA(textSize, 1e9f, 0, label.c_str()).x;
                    drawInlineValue(node, pd, {x0, at->y}, b.x - pad, textSize / baseSize);
                }
                if (side == 1) {
                    const ImVec2 ts = font->CalcTextSizeA(textSize, 1e9f, 0, pd.name.c_str());
                    dl->AddText(font, textSize, {at->x - pinR - pad - ts.x, y}, IM_COL32(210, 210, 215, 255), pd.name.c_str());
                }
            }
        }
    }
    if (showRows) {
        const std::size_t rows = def->inputs.size() + def->outputs.size();
        double y = p[1] + kTitleHeight + double(rows) * kRowHeight;
        for (const ParamDef& pd : def->params) {
            if (pd.inputValue || !paramInUse(doc_.graph(), node, *def, pd)) continue;  // on its input's row, or unused
            const ImVec2 at = toScreen({p[0] + 8, y + (kRowHeight - textSize / zoom_) * 0.5});
            const ParamValue v = doc_.graph().param(node, pd.name);
            const std::string text = pd.name + ": " + formatParam(pd, v);
            dl->PushClipRect(at, {b.x - pad, at.y + textSize + 2}, true);
            if (pd.type == ParamType::Color) {
                const float s = textSize * 0.8f;
                dl->AddRectFilled({b.x - pad - s, at.y}, {b.x - pad, at.y + s},
                                  IM_COL32(int(v.number[0] * 255), int(v.number[1] * 255), int(v.number[2] * 255), 255));
            }
            dl->AddText(font, textSize, at, IM_COL32(170, 175, 185, 255), text.c_str());
            dl->PopClipRect();
            y += kRowHeight;
        }
    }
}

// An unlinked input's value as a widget on its row (Blender's inline values), from x0 to x1 at the
// row's centre y; edits are parameter edits, a drag one undo step.
void NodeCanvas::drawInlineValue(const Node& node, const PinDef& pin, ImVec2 centreLeft, float x1, float fontScale) {
    const NodeDef& def = *findNodeDef(node.type);
    const ParamDef& pd = def.params[static_cast<std::size_t>(pin.valueParam)];
    const float width = x1 - centreLeft.x;
    if (width < 24.0f) return;
    ParamValue v = doc_.graph().param(node, pd.name);
    ImGui::PushID(node.id);
    ImGui::PushID(pin.name.c_str());
    ImGui::SetWindowFontScale(fontScale);
    ImGui::SetCursorScreenPos({centreLeft.x, centreLeft.y - ImGui::GetFrameHeight() * 0.5f});
    ImGui::SetNextItemWidth(width);
    const bool changed = numericParamWidget("##value", pd, v, dimension(shownType(node, pin)), true);
    inlineHovered_ = inlineHovered_ || ImGui::IsItemHovered() || ImGui::IsItemActive();
    if (changed) {
        std::string error;
        if (!doc_.execute(makeSetParam(node.id, pd.name, v), error)) refuse(error);
    }
    if (ImGui::IsItemDeactivated()) doc_.closeMerge();
    ImGui::SetWindowFontScale(1.0f);
    ImGui::PopID();
    ImGui::PopID();
}

// [SECTION] Input
void NodeCanvas::handleMouse() {
    if (inlineHovered_) hovered_ = false;  // the gesture is the inline value widget's
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const bool space = ImGui::IsKeyDown(GLFW_KEY_SPACE) && !io.WantTextInput;

    // Zoom about the cursor.
    if (hovered_ && io.MouseWheel != 0.0f && drag_ == Drag::None) {
        const CanvasPoint c = toCanvas(mouse);
        zoom_ = std::clamp(zoom_ * std::pow(1.15, double(io.MouseWheel)), kMinZoom, kMaxZoom);
        pan_ = {c[0] - double(mouse.x - regionMin_.x) / zoom_, c[1] - double(mouse.y - regionMin_.y) / zoom_};
    }
    // Pan: middle drag, or space + left drag.
    if (hovered_ && drag_ == Drag::None && (ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || (space && ImGui::IsMouseClicked(0)))) {
        drag_ = Drag::Pan;
        dragStart_ = mouse;
    }
    if (drag_ == Drag::Pan) {
        pan_[0] -= double(io.MouseDelta.x) / zoom_;
        pan_[1] -= double(io.MouseDelta.y) / zoom_;
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(0)) drag_ = Drag::None;
        return;
    }

    if (hovered_ && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && drag_ == Drag::None) {
        if (auto n = nodeAt(mouse); n && !selection_.count(*n)) selection_ = {*n};
        if (!nodeAt(mouse)) openAddMenu();
        else ImGui::OpenPopup("##nodemenu");
    }
    if (ImGui::BeginPopup("##nodemenu")) {
        if (ImGui::MenuItem("Duplicate", "Ctrl+D")) duplicate();
        if (ImGui::MenuItem("Copy", "Ctrl+C")) copy();
        if (ImGui::MenuItem("Cut", "Ctrl+X")) cut();
        if (ImGui::MenuItem("Delete", "Del / X")) deleteSelection();
        if (ImGui::MenuItem("Frame", "F")) frameSelection();
        ImGui::EndPopup();
    }

    if (hovered_ && ImGui::IsMouseClicked(0) && drag_ == Drag::None) {
        dragStart_ = mouse;
        dragMoved_ = false;
        if (auto pin = pinAt(mouse)) {
            drag_ = Drag::Link;
            detaching_.reset();
            linkFrom_ = *pin;
            if (pin->input) {
                // Pressing on a linked input picks its link up, to re-plug or detach it.
                for (const Link& l : doc_.graph().links)
                    if (l.to == pin->pin) {
                        detaching_ = l.to;
                        linkFrom_ = {l.from, false};
                    }
            }
        } else if (auto node = nodeAt(mouse)) {
            if (io.KeyCtrl || io.KeyShift) {
                if (!selection_.erase(*node)) selection_.insert(*node);
            } else if (!selection_.count(*node)) {
                selection_ = {*node};
            }
            drag_ = Drag::Nodes;
            dragNodesStart_.clear();
            for (NodeId id : selection_) dragNodesStart_[id] = nodePosition(id);
        } else {
            drag_ = Drag::Box;
            if (!io.KeyCtrl && !io.KeyShift) selection_.clear();
        }
    }

    if (drag_ == Drag::Nodes) {
        const ImVec2 d = sub(mouse, dragStart_);
        if (length(d) > 0.0f && !dragNodesStart_.empty()) {
            std::map<NodeId, CanvasPoint> to;
            for (const auto& [id, p] : dragNodesStart_) to[id] = {p[0] + double(d.x) / zoom_, p[1] + double(d.y) / zoom_};
            if (dragMoved_ || length(d) >= 2.0f) {
                dragMoved_ = true;
                run(makeMoveNodes(std::move(to)));  // merged into one step while the drag lasts
            }
        }
        if (!ImGui::IsMouseDown(0)) {
            doc_.closeMerge();
            drag_ = Drag::None;
        }
    } else if (drag_ == Drag::Link) {
        linkProblem_.reset();
        if (auto target = pinAt(mouse); target && !(target->pin == linkFrom_.pin && target->input == linkFrom_.input)) {
            if (target->input == linkFrom_.input) linkProblem_ = std::string(target->input ? "both pins are inputs" : "both pins are outputs");
            else {
                const PinRef from = linkFrom_.input ? target->pin : linkFrom_.pin;
                const PinRef to = linkFrom_.input ? linkFrom_.pin : target->pin;
                if (!(detaching_ && *detaching_ == to)) linkProblem_ = checkLink(doc_.graph(), from, to);
            }
        }
        if (!ImGui::IsMouseDown(0)) {
            drag_ = Drag::None;
            finishLinkDrag(mouse);
        }
    } else if (drag_ == Drag::Box) {
        if (!ImGui::IsMouseDown(0)) {
            drag_ = Drag::None;
            const CanvasPoint a = toCanvas(dragStart_), b = toCanvas(mouse);
            const double x0 = std::min(a[0], b[0]), x1 = std::max(a[0], b[0]);
            const double y0 = std::min(a[1], b[1]), y1 = std::max(a[1], b[1]);
            for (const Node& n : doc_.graph().nodes) {
                const NodeDef* def = findNodeDef(n.type);
                if (!def) continue;
                const CanvasPoint p = nodePosition(n.id);
                if (p[0] <= x1 && p[0] + kNodeWidth >= x0 && p[1] <= y1 && p[1] + nodeHeight(doc_.graph(), n, *def) >= y0) selection_.insert(n.id);
            }
        }
    }
}

void NodeCanvas::finishLinkDrag(ImVec2 mouse) {
    const auto target = pinAt(mouse);
    if (!target) {
        if (detaching_) {
            run(makeDisconnect(*detaching_));  // dragged off an input: detach
        } else if (!nodeAt(mouse)) {
            addAt_ = toCanvas(mouse);
            addPending_ = linkFrom_;
            addMenuRequested_ = true;  // dropped on empty canvas: add a node and connect it
        }
        detaching_.reset();
        return;
    }
    if (target->pin == linkFrom_.pin || (detaching_ && target->input && target->pin == *detaching_)) {
        detaching_.reset();
        return;
    }
    if (target->input == linkFrom_.input) {
        refuse(target->input ? "cannot link two inputs" : "cannot link two outputs");
        detaching_.reset();
        return;
    }
    const Link link = linkFrom_.input ? Link{target->pin, linkFrom_.pin} : Link{linkFrom_.pin, target->pin};
    if (detaching_) {
        std::vector<std::unique_ptr<EditCommand>> steps;
        steps.push_back(makeDisconnect(*detaching_));
        steps.push_back(makeConnect(link));
        run(makeGroup(std::move(steps), "Relink " + std::to_string(link.to.node) + "." + link.to.pin));
    } else {
        run(makeConnect(link));
    }
    detaching_.reset();
}

void NodeCanvas::handleKeys() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || addMenuOpen_) return;
    if (!hovered_ && !ImGui::IsWindowFocused()) return;
    const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
    if (keyPressed(GLFW_KEY_TAB) || (shift && keyPressed(GLFW_KEY_A))) openAddMenu();
    else if (ctrl && keyPressed(GLFW_KEY_A)) selectAll();
    if ((ctrl || shift) && keyPressed(GLFW_KEY_D)) duplicate();
    if (ctrl && keyPressed(GLFW_KEY_C)) copy();
    if (ctrl && keyPressed(GLFW_KEY_X)) cut();
    else if (!ctrl && keyPressed(GLFW_KEY_X)) deleteSelection();
    if (ctrl && keyPressed(GLFW_KEY_V)) paste();
    if (keyPressed(GLFW_KEY_DELETE) || keyPressed(GLFW_KEY_BACKSPACE)) deleteSelection();
    if (!ctrl && keyPressed(GLFW_KEY_F)) frameSelection();
    if (keyPressed(GLFW_KEY_HOME)) frameAll();
    if (keyPressed(GLFW_KEY_ESCAPE)) {
        if (drag_ == Drag::Link || drag_ == Drag::Box) drag_ = Drag::None;
        else selection_.clear();
    }
}

void NodeCanvas::refuse(const std::string& why) {
    refusal_ = why;
    refusalUntil_ = now() + 2.5;
    log_.error(why);
}

bool NodeCanvas::run(std::unique_ptr<EditCommand> command) {
    std::string error;
    if (doc_.execute(std::move(command), error)) {
        refusal_.clear();
        return true;
    }
    refuse(error);
    return false;
}

// [SECTION] Actions
void NodeCanvas::setSelection(std::set<NodeId> nodes) {
    selection_.clear();
    for (NodeId id : nodes)
        if (doc_.graph().findNode(id)) selection_.insert(id);
}

void NodeCanvas::selectAll() {
    selection_.clear();
    for (const Node& n : doc_.graph().nodes) selection_.insert(n.id);
}

void NodeCanvas::copy() {
    if (selection_.empty()) return;
    ImGui::SetClipboardText(copyNodes(doc_.preset(), selection_).c_str());
    log_.info("copied " + std::to_string(selection_.size()) + " node(s)");
}

void NodeCanvas::cut() {
    if (selection_.empty()) return;
    copy();
    if (run(makeRemoveNodes(selection_))) selection_.clear();
}

void NodeCanvas::paste() {
    const char* text = ImGui::GetClipboardText();
    if (!text || !*text) {
        refuse("the clipboard is empty");
        return;
    }
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const bool inside = mouse.x >= regionMin_.x && mouse.y >= regionMin_.y && mouse.x < regionMax_.x && mouse.y < regionMax_.y;
    const CanvasPoint at = toCanvas(inside ? mouse : ImVec2{(regionMin_.x + regionMax_.x) * 0.5f, (regionMin_.y + regionMax_.y) * 0.5f});
    if (run(makePaste(text, at))) setSelection({doc_.lastCreated().begin(), doc_.lastCreated().end()});
}

void NodeCanvas::duplicate() {
    if (selection_.empty()) return;
    CanvasPoint minPos{1e300, 1e300};
    for (NodeId id : selection_) {
        const CanvasPoint p = nodePosition(id);
        minPos = {std::min(minPos[0], p[0]), std::min(minPos[1], p[1])};
    }
    if (run(makePaste(copyNodes(doc_.preset(), selection_), {minPos[0] + 30, minPos[1] + 30}, "Duplicate")))
        setSelection({doc_.lastCreated().begin(), doc_.lastCreated().end()});
}

void NodeCanvas::deleteSelection() {
    if (selection_.empty()) return;
    if (run(makeRemoveNodes(selection_))) selection_.clear();
}

void NodeCanvas::frame(const std::set<NodeId>& nodes) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Node& n : doc_.graph().nodes) {
        const NodeDef* def = findNodeDef(n.type);
        if (!def || (!nodes.empty() && !nodes.count(n.id))) continue;
        const CanvasPoint p = nodePosition(n.id);
        x0 = std::min(x0, p[0]);
        y0 = std::min(y0, p[1]);
        x1 = std::max(x1, p[0] + kNodeWidth);
        y1 = std::max(y1, p[1] + nodeHeight(doc_.graph(), n, *def));
    }
    if (x0 > x1) return;
    const double margin = 40;
    const double w = std::max(1.0, double(regionMax_.x - regionMin_.x)), h = std::max(1.0, double(regionMax_.y - regionMin_.y));
    zoom_ = std::clamp(std::min(w / (x1 - x0 + 2 * margin), h / (y1 - y0 + 2 * margin)), kMinZoom, 1.5);
    pan_ = {(x0 + x1) * 0.5 - w * 0.5 / zoom_, (y0 + y1) * 0.5 - h * 0.5 / zoom_};
}

void NodeCanvas::frameSelection() { frame(selection_); }
void NodeCanvas::frameAll() { frame({}); }

// [SECTION] Add-node menu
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
