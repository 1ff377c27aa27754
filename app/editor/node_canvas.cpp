// The node canvas: geometry, drawing and the actions the handlers, menus and scripts share. The
// mouse and keyboard handlers are in canvas_input.cpp, the add-node menu in add_node_menu.cpp.
#include "app/editor/node_canvas.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "app/editor/canvas_layout.h"

namespace relevo::editor {
using namespace canvas;
namespace {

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

std::string NodeBadge::label() const {
    return (kind == Kind::Error ? "error: " : kind == Kind::Warning ? "warning: " : "shader: ") + message;
}

NodeCanvas::NodeCanvas(Document& document, EditorLog& log) : doc_(document), log_(log) { resetView(); }

void NodeCanvas::resetView() {
    pan_ = doc_.preset().editor.pan;
    zoom_ = std::clamp(doc_.preset().editor.zoom, kMinZoom, kMaxZoom);
    selection_.clear();
    firstFrame_ = true;
    openGroup_.reset();
    ++groupViewEpoch_;  // another document: the group view is rebuilt even at the same revision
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
    if (!shown(pin.node)) {
        // At the top level, a grouped node's pin is on its group's box when the box shows it.
        const GroupView& v = groupView();
        const auto it = v.pins.find({pin, input});
        if (openGroup_ || it == v.pins.end()) return std::nullopt;
        return toScreen(it->second);
    }
    const CanvasPoint p = nodePosition(pin.node);
    if (collapsed(pin.node))  // every pin on the title bar's edges
        return toScreen({p[0] + (input ? 0.0 : nodeWidth(*n)), p[1] + kTitleHeight * 0.5});
    const int row = input ? static_cast<int>(def->outputs.size()) + i : i;  // nodeHeight's rows
    return toScreen({p[0] + (input ? 0.0 : nodeWidth(*n)), p[1] + kTitleHeight + (row + 0.5) * kRowHeight});
}

std::optional<ImVec2> NodeCanvas::nodeTitleScreen(NodeId node) const {
    const Node* n = doc_.graph().findNode(node);
    if (!n || !shown(node)) return std::nullopt;
    const CanvasPoint p = nodePosition(node);
    return toScreen({p[0] + nodeWidth(*n) * 0.4, p[1] + kTitleHeight * 0.5});
}

std::optional<NodeCanvas::PinHit> NodeCanvas::pinAt(ImVec2 s) const {
    const float radius = std::max(8.0f, f(kPinRadius * zoom_ * 1.8));
    std::optional<PinHit> best;
    float bestDistance = radius;
    auto consider = [&](const PinRef& ref, bool input, std::optional<ImVec2> at) {
        const float d = at ? length(sub(*at, s)) : 1e9f;
        if (d < bestDistance) {
            bestDistance = d;
            best = PinHit{ref, input};
        }
    };
    if (!openGroup_)  // a group box's pins are its nodes' pins
        for (const auto& [key, at] : groupView().pins) consider(key.first, key.second, toScreen(at));
    for (const Node& n : doc_.graph().nodes) {
        const NodeDef* def = findNodeDef(n.type);
        if (!def || !shown(n.id)) continue;
        for (int side = 0; side < 2; ++side) {
            const auto& pins = side == 0 ? def->inputs : def->outputs;
            for (const PinDef& pd : pins) {
                const PinRef ref{n.id, pd.name};
                consider(ref, side == 0, pinScreen(ref, side == 0));
            }
        }
    }
    return best;
}

std::optional<NodeId> NodeCanvas::nodeAt(ImVec2 s) const {
    const auto& nodes = doc_.graph().nodes;
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
        const NodeDef* def = findNodeDef(it->type);
        if (!def || !shown(it->id)) continue;
        const CanvasPoint c = toCanvas(s), p = nodePosition(it->id);
        if (c[0] >= p[0] && c[0] <= p[0] + nodeWidth(*it) && c[1] >= p[1] && c[1] <= p[1] + boxHeight(*it, *def)) return it->id;
    }
    return std::nullopt;
}

PinType NodeCanvas::shownType(const Node& node, const PinDef& pin) const {
    if (pin.type != PinType::Generic) return pin.type;
    const ValidatedGraph& v = const_cast<Document&>(doc_).validated();
    auto it = v.genericTypes.find(node.id);
    return it == v.genericTypes.end() ? PinType::Generic : it->second;
}

double NodeCanvas::thumbnailSpace(NodeId node) const {
    return thumbnail && !collapsed(node) && thumbnail(node) ? kThumbnailSide + 2 * kThumbnailPad : 0.0;
}

bool NodeCanvas::collapsed(NodeId node) const { return doc_.preset().editor.collapsed.count(node) > 0; }

double NodeCanvas::boxHeight(const Node& node, const NodeDef& def) const {
    if (collapsed(node.id)) return kTitleHeight;
    return nodeHeight(doc_.graph(), node, def) + thumbnailSpace(node.id);
}

void NodeCanvas::toggleCollapseSelection() {
    if (selection_.empty()) return;
    const bool all = std::all_of(selection_.begin(), selection_.end(), [&](NodeId id) { return collapsed(id); });
    run(makeSetCollapsed(selection_, !all));
}

std::optional<std::pair<ImVec2, ImVec2>> NodeCanvas::nodeScreenRect(NodeId id) const {
    const Node* n = doc_.graph().findNode(id);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    if (!def || !shown(id)) return std::nullopt;
    const CanvasPoint p = nodePosition(id);
    return std::pair{toScreen(p), toScreen({p[0] + nodeWidth(*n), p[1] + boxHeight(*n, *def)})};
}

std::optional<std::pair<ImVec2, ImVec2>> NodeCanvas::thumbnailScreenRect(NodeId id) const {
    const Node* n = doc_.graph().findNode(id);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    if (!def || !shown(id) || thumbnailSpace(id) <= 0) return std::nullopt;
    const CanvasPoint p = nodePosition(id);
    const double x0 = p[0] + (kNodeWidth - kThumbnailSide) * 0.5, y0 = p[1] + nodeHeight(doc_.graph(), *n, *def) + kThumbnailPad;
    return std::pair{toScreen({x0, y0}), toScreen({x0 + kThumbnailSide, y0 + kThumbnailSide})};
}

// [SECTION] Drawing
void NodeCanvas::drawThumbnail(ImDrawList* dl, const Node& node) {
    if (!thumbnail || collapsed(node.id)) return;
    const auto t = thumbnail(node.id);
    const auto rect = thumbnailScreenRect(node.id);
    if (t && rect) drawThumbnailAt(dl, *t, rect->first, rect->second);
}

void NodeCanvas::drawThumbnailAt(ImDrawList* dl, const Thumbnail& thumb, ImVec2 t0, ImVec2 t1) {
    const Thumbnail* t = &thumb;
    if (t->texture) dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(t->texture)), t0, t1);
    else dl->AddRectFilled(t0, t1, IM_COL32(40, 42, 48, 255));
    dl->AddRect(t0, t1, IM_COL32(20, 20, 24, 255));
    if (t->stale) {
        // Out of date: dimmed, with a marker in the corner until the new image arrives.
        dl->AddRectFilled(t0, t1, IM_COL32(30, 31, 36, 110));
        const float r = std::max(3.0f, f(5 * zoom_));
        const ImVec2 c{t1.x - r - 2, t0.y + r + 2};
        dl->AddCircleFilled(c, r, IM_COL32(230, 180, 60, 230));
        dl->AddCircle(c, r, IM_COL32(20, 20, 24, 255));
    }
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (hovered_ && drag_ == Drag::None && mouse.x >= t0.x && mouse.x < t1.x && mouse.y >= t0.y && mouse.y < t1.y && !t->tooltip.empty())
        ImGui::SetTooltip("%s", t->tooltip.c_str());
}

void NodeCanvas::draw(const NodeBadges& badges) {
    updateAutoLayout();
    regionMin_ = ImGui::GetCursorScreenPos();
    ImVec2 size = ImGui::GetContentRegionAvail();
    size.x = std::max(size.x, 50.0f);
    size.y = std::max(size.y, 50.0f);
    regionMax_ = add(regionMin_, size);
    if (firstFrame_) {
        // A document opens framed unless its saved view already shows every node whole.
        firstFrame_ = false;
        if (!autoPositions_.empty() || !everyNodeVisible()) frameAll();
    }

    ImGui::InvisibleButton("##canvas", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    ImGui::SetItemAllowOverlap();  // the nodes' inline value widgets lie over it
    hovered_ = ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem);
    inlineHovered_ = false;  // drawNode sets it for this frame's widgets

    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(regionMin_, regionMax_, true);
    dl->AddRectFilled(regionMin_, regionMax_, IM_COL32(30, 31, 36, 255));
    if (openGroup_ && *openGroup_ >= doc_.preset().editor.groups.size()) closeGroup();  // undone or deleted meanwhile
    drawGrid(dl);
    if (!openGroup_) drawFrames(dl);  // frames belong to the top level
    drawLinks(dl);
    for (const Node& n : doc_.graph().nodes)
        if (shown(n.id)) drawNode(dl, n, badges);
    drawGroups(dl);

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
    drawMinimap(dl);
    dl->PopClipRect();

    if (!handleMinimap()) handleMouse();
    frameMenu();
    groupMenu();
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

std::optional<ImVec2> NodeCanvas::linkPointScreen(const Link& link, float t) const {
    const auto ends = linkEnds(link);
    if (!ends) return std::nullopt;
    const ImVec2* a = &ends->first;
    const ImVec2* b = &ends->second;
    // The curve drawLinks draws: a cubic Bézier with horizontal tangents at both pins.
    const float dx = std::max(f(30 * zoom_), std::abs(b->x - a->x) * 0.5f), s = 1 - t;
    const ImVec2 c1 = add(*a, {dx, 0}), c2 = sub(*b, {dx, 0});
    const float w0 = s * s * s, w1 = 3 * s * s * t, w2 = 3 * s * t * t, w3 = t * t * t;
    return ImVec2{w0 * a->x + w1 * c1.x + w2 * c2.x + w3 * b->x, w0 * a->y + w1 * c1.y + w2 * c2.y + w3 * b->y};
}

std::optional<Link> NodeCanvas::linkAt(ImVec2 screen) const {
    std::optional<Link> best;
    float bestDistance = 6.0f;  // pixels
    for (const Link& l : doc_.graph().links)
        for (int i = 0; i <= 32; ++i)
            if (const auto p = linkPointScreen(l, float(i) / 32.0f); p && length(sub(*p, screen)) < bestDistance) {
                bestDistance = length(sub(*p, screen));
                best = l;
            }
    return best;
}

bool NodeCanvas::insertReroute(const Link& link, CanvasPoint at) {
    Graph preview = doc_.graph();
    const NodeId id = preview.addNode("reroute");  // the id the add command gives it
    if (!id) return false;
    const NodeDef& def = *findNodeDef("reroute");
    std::vector<std::unique_ptr<EditCommand>> steps;
    steps.push_back(makeAddNode("reroute", {at[0] - kRerouteWidth / 2, at[1] - kTitleHeight / 2}));
    steps.push_back(makeConnect({link.from, {id, def.inputs.front().name}}));
    steps.push_back(makeConnect({{id, def.outputs.front().name}, link.to}));  // replaces the link into link.to
    if (!run(makeGroup(std::move(steps), "Insert reroute"))) return false;
    setSelection({id});
    return true;
}

void NodeCanvas::drawLinks(ImDrawList* dl) const {
    for (const Link& l : doc_.graph().links) {
        if (drag_ == Drag::Link && detaching_ && l.to == *detaching_) continue;  // picked up by the mouse
        const auto ends = linkEnds(l);
        if (!ends) continue;
        const ImVec2* a = &ends->first;
        const ImVec2* b = &ends->second;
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
    const ImVec2 a = toScreen(p), b = toScreen({p[0] + nodeWidth(node), p[1] + boxHeight(node, *def)});
    if (b.x < regionMin_.x || a.x > regionMax_.x || b.y < regionMin_.y || a.y > regionMax_.y) return;
    const float rounding = f(5 * zoom_);
    const bool selected = selection_.count(node.id) > 0;
    const bool hasBadge = badges.count(node.id) > 0;
    // A muted node is drawn dim, with a grey title bar saying so (it is bypassed: validate()).
    dl->AddRectFilled(a, b, node.muted ? IM_COL32(40, 40, 44, 200) : IM_COL32(52, 54, 62, 240), rounding);
    drawThumbnail(dl, node);
    const ImVec2 titleMax{b.x, a.y + f(kTitleHeight * zoom_)};
    const ImU32 titleCol = node.muted                               ? IM_COL32(75, 75, 75, 255)
                           : def->category == NodeCategory::Noise    ? IM_COL32(70, 95, 140, 255)
                           : def->category == NodeCategory::Texture ? IM_COL32(120, 90, 50, 255)
                           : def->category == NodeCategory::Color  ? IM_COL32(110, 80, 120, 255)
                           : def->category == NodeCategory::Output ? IM_COL32(140, 70, 70, 255)
                           : def->category == NodeCategory::Input  ? IM_COL32(80, 120, 80, 255)
                                                                   : IM_COL32(85, 85, 100, 255);
    dl->AddRectFilled(a, titleMax, titleCol, rounding, collapsed(node.id) ? ImDrawFlags_RoundCornersAll : ImDrawFlags_RoundCornersTop);
    dl->AddRect(a, b, selected ? IM_COL32(255, 200, 80, 255) : (hasBadge ? IM_COL32(220, 70, 60, 255) : IM_COL32(20, 20, 24, 255)),
                rounding, 0, selected ? 2.5f : 1.5f);
    if (previewedNode_ == node.id)  // what the preview shows instead of the material (the preview's caption)
        dl->AddRect({a.x - 3, a.y - 3}, {b.x + 3, b.y + 3}, IM_COL32(140, 205, 255, 255), rounding + 3, 0, 2.0f);

    // Text scales with the zoom but never below a readable size; when the nodes get too small for
    // it, parameters are hidden first and titles last.
    ImFont* font = ImGui::GetFont();
    const float baseSize = ImGui::GetFontSize();
    const float textSize = std::clamp(baseSize * f(zoom_), 9.0f, baseSize * 2.5f);
    const bool showTitle = baseSize * zoom_ >= 5.0;
    // Rows only while their text is drawn at the nodes' own scale (never enlarged past the row it is on
    // into the neighbours); titles a little longer, clipped to the title bar.
    const bool showRows = baseSize * zoom_ >= 9.0 && !collapsed(node.id);
    const float pad = f(6 * zoom_);
    if (showTitle) {
        const std::string title = def->title + "  #" + std::to_string(node.id) + (node.muted ? "  (muted)" : "");
        dl->PushClipRect(a, {titleMax.x - f(4 * zoom_), titleMax.y}, true);
        dl->AddText(font, textSize, {a.x + pad, a.y + (titleMax.y - a.y - textSize) * 0.5f}, IM_COL32(240, 240, 240, 255),
                    title.c_str());
        dl->PopClipRect();
    }
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (hasBadge) {
        const ImVec2 c{titleMax.x - f(12 * zoom_), (a.y + titleMax.y) * 0.5f};
        const float r = f(7 * zoom_);
        dl->AddCircleFilled(c, r, IM_COL32(220, 60, 50, 255));
        if (showTitle) dl->AddText(font, textSize, {c.x - textSize * 0.15f, c.y - textSize * 0.5f}, IM_COL32_WHITE, "!");
        if (hovered_ && length(sub(mouse, c)) <= std::max(r, 8.0f) && drag_ == Drag::None) {
            ImGui::BeginTooltip();
            for (const NodeBadge& badge : badges.at(node.id)) ImGui::TextUnformatted(badge.label().c_str());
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
        if (Status done = doc_.execute(makeSetParam(node.id, pd.name, v)); !done) refuse(done.error().message);
    }
    if (ImGui::IsItemDeactivated()) doc_.closeMerge();
    ImGui::SetWindowFontScale(1.0f);
    ImGui::PopID();
    ImGui::PopID();
}


// [SECTION] Actions
void NodeCanvas::setSelection(std::set<NodeId> nodes) {
    selection_.clear();
    for (NodeId id : nodes)
        if (doc_.graph().findNode(id)) selection_.insert(id);
}

void NodeCanvas::selectAll() {  // inside a group: its nodes; at the top level every node (and so every group)
    selection_.clear();
    for (const Node& n : doc_.graph().nodes)
        if (!openGroup_ || shown(n.id)) selection_.insert(n.id);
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
    auto paste = makePaste(copyNodes(doc_.preset(), selection_), {minPos[0] + 30, minPos[1] + 30}, "Duplicate");
    const auto group = selectedGroup();  // a whole group duplicated is a group again
    if (group && doc_.preset().editor.groups[*group].nodes == selection_) {
        NodeGroup like = doc_.preset().editor.groups[*group];
        like.name += " copy";
        paste = makeAsNewNodeGroup(std::move(paste), std::move(like));
    }
    if (run(std::move(paste))) setSelection({doc_.lastCreated().begin(), doc_.lastCreated().end()});
}

void NodeCanvas::deleteSelection() {
    if (selection_.empty()) return;
    if (run(makeRemoveNodes(selection_))) selection_.clear();
}

void NodeCanvas::toggleMuteSelection() {
    if (selection_.empty()) return;
    const bool allMuted = std::all_of(selection_.begin(), selection_.end(), [&](NodeId id) {
        const Node* n = doc_.graph().findNode(id);
        return n && n->muted;
    });
    run(makeSetMuted(selection_, !allMuted));
}

std::array<double, 4> NodeCanvas::shownExtent(const std::set<NodeId>& nodes, bool withGroupSides) const {
    std::array<double, 4> r{1e300, 1e300, -1e300, -1e300};
    auto grow = [&](const std::array<double, 4>& b) { r = {std::min(r[0], b[0]), std::min(r[1], b[1]), std::max(r[2], b[2]), std::max(r[3], b[3])}; };
    for (const ShownBox& box : shownBoxes()) {
        const std::set<NodeId> stands = boxNodes(box);
        if (nodes.empty() || std::any_of(stands.begin(), stands.end(), [&](NodeId id) { return nodes.count(id) > 0; })) grow(box.rect);
    }
    if (withGroupSides && openGroup_)
        for (const GroupView::Box& b : groupView().boxes) grow(b.rect);
    return r;
}

void NodeCanvas::frame(const std::set<NodeId>& nodes) {
    const auto [x0, y0, x1, y1] = shownExtent(nodes, nodes.empty());  // framing all: an opened group's sides too
    if (x0 > x1) return;
    const double margin = 40;
    const double w = std::max(1.0, double(regionMax_.x - regionMin_.x)), h = std::max(1.0, double(regionMax_.y - regionMin_.y));
    zoom_ = std::clamp(std::min(w / (x1 - x0 + 2 * margin), h / (y1 - y0 + 2 * margin)), kMinZoom, 1.5);
    pan_ = {(x0 + x1) * 0.5 - w * 0.5 / zoom_, (y0 + y1) * 0.5 - h * 0.5 / zoom_};
}

bool NodeCanvas::everyNodeVisible() const {  // every box this level draws
    for (const ShownBox& box : shownBoxes()) {
        const ImVec2 a = toScreen({box.rect[0], box.rect[1]}), b = toScreen({box.rect[2], box.rect[3]});
        if (a.x < regionMin_.x || a.y < regionMin_.y || b.x > regionMax_.x || b.y > regionMax_.y) return false;
    }
    return true;
}

void NodeCanvas::frameSelection() { frame(selection_); }
void NodeCanvas::frameAll() { frame({}); }


}  // namespace relevo::editor
