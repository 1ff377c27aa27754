// The canvas's minimap: when the graph does not fit the view, every node as a rectangle in the lower
// right corner (a group as its box at the top level) with the view's outline; a click or drag there moves the view.
#include "app/editor/canvas_layout.h"
#include "app/editor/node_canvas.h"

namespace relevo::editor {
using namespace canvas;

std::optional<NodeCanvas::Minimap> NodeCanvas::minimap() const {
    if (everyNodeVisible()) return std::nullopt;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const ShownBox& box : shownBoxes()) {
        x0 = std::min(x0, box.rect[0]);
        y0 = std::min(y0, box.rect[1]);
        x1 = std::max(x1, box.rect[2]);
        y1 = std::max(y1, box.rect[3]);
    }
    // The view's outline belongs in the map too.
    const CanvasPoint lo = toCanvas(regionMin_), hi = toCanvas(regionMax_);
    x0 = std::min(x0, lo[0]);
    y0 = std::min(y0, lo[1]);
    x1 = std::max(x1, hi[0]);
    y1 = std::max(y1, hi[1]);
    if (x0 >= x1 || y0 >= y1) return std::nullopt;
    const float side = std::min(200.0f, (regionMax_.x - regionMin_.x) * 0.3f);
    const double scale = side / std::max(x1 - x0, y1 - y0);
    Minimap m;
    m.scale = scale;
    m.origin = {x0, y0};
    m.max = {regionMax_.x - 10, regionMax_.y - 10};
    m.min = {m.max.x - f((x1 - x0) * scale), m.max.y - f((y1 - y0) * scale)};
    return m;
}

void NodeCanvas::drawMinimap(ImDrawList* dl) const {
    const auto m = minimap();
    if (!m) return;
    auto at = [&](CanvasPoint p) { return ImVec2{m->min.x + f((p[0] - m->origin[0]) * m->scale), m->min.y + f((p[1] - m->origin[1]) * m->scale)}; };
    dl->AddRectFilled({m->min.x - 4, m->min.y - 4}, {m->max.x + 4, m->max.y + 4}, IM_COL32(20, 21, 25, 220), 4.0f);
    for (const ShownBox& box : shownBoxes()) {
        const bool selected = box.group ? selectedGroup() == box.group : selection_.count(box.node) > 0;
        const ImU32 col = selected ? IM_COL32(255, 200, 80, 255) : box.group ? IM_COL32(110, 150, 120, 255) : IM_COL32(120, 124, 140, 255);
        dl->AddRectFilled(at({box.rect[0], box.rect[1]}), at({box.rect[2], box.rect[3]}), col);
    }
    dl->AddRect(at(toCanvas(regionMin_)), at(toCanvas(regionMax_)), IM_COL32(230, 230, 235, 255), 0.0f, 0, 1.5f);
}

bool NodeCanvas::handleMinimap() {
    const auto m = minimap();
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const bool over = m && mouse.x >= m->min.x && mouse.x <= m->max.x && mouse.y >= m->min.y && mouse.y <= m->max.y;
    if (drag_ == Drag::None && !(over && hovered_ && ImGui::IsMouseClicked(0))) return false;
    if (drag_ != Drag::None && drag_ != Drag::Minimap) return false;
    drag_ = ImGui::IsMouseDown(0) ? Drag::Minimap : Drag::None;
    if (!m) return true;
    // The view centred on the canvas point under the cursor.
    const CanvasPoint c{m->origin[0] + double(mouse.x - m->min.x) / m->scale, m->origin[1] + double(mouse.y - m->min.y) / m->scale};
    const double w = double(regionMax_.x - regionMin_.x) / zoom_, h = double(regionMax_.y - regionMin_.y) / zoom_;
    pan_ = {c[0] - w * 0.5, c[1] - h * 0.5};
    return true;
}

}  // namespace relevo::editor
