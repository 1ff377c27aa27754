// The colour ramp and float curve editors (app/editor/ramp_widgets.h).
#include "app/editor/ramp_widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/node_def.h"
#include "core/ramp_curve.h"

namespace relevo::editor {
namespace {

std::string slot(const char* base, int i) { return std::string(base) + "_" + std::to_string(i + 1); }
ImU32 toColor(const Rgb& c) {
    auto u = [](double x) { return static_cast<int>(std::clamp(x, 0.0, 1.0) * 255.0 + 0.5); };
    return IM_COL32(u(c[0]), u(c[1]), u(c[2]), 255);
}

}  // namespace

void RampWidgets::edit(NodeId node, std::vector<std::pair<std::string, ParamValue>> values, const std::string& what) {
    Status done;
    if (values.size() == 1) {  // a drag: consecutive edits of one parameter merge into one undo step
        done = doc_.execute(makeSetParam(node, values[0].first, std::move(values[0].second)));
    } else {
        std::vector<std::unique_ptr<EditCommand>> commands;
        for (auto& [name, value] : values) commands.push_back(makeSetParam(node, name, std::move(value)));
        done = doc_.execute(makeGroup(std::move(commands), what));
    }
    if (!done) log_.error(done.error().message);
}

void RampWidgets::draw(const Node& node) {
    const NodeDef* def = findNodeDef(node.type);
    if (!def) return;
    if (selectedNode_ != node.id) selectedNode_ = node.id, selected_ = 0;
    if (def->editor == NodeEditorWidget::ColorRamp) drawColorRamp(node, *def);
    if (def->editor == NodeEditorWidget::FloatCurve) drawFloatCurve(node, *def);
}

void RampWidgets::drawColorRamp(const Node& node, const NodeDef&) {
    const Graph& g = doc_.graph();
    const int count = std::clamp(g.param(node, "stops").asInt(), 2, 8);
    const auto mode = static_cast<RampInterpolation>(g.param(node, "interpolation").asInt());
    std::vector<RampStop> stops;
    for (int i = 0; i < count; ++i) stops.push_back({g.param(node, slot("position", i)).number[0], g.param(node, slot("color", i)).number});
    selected_ = std::clamp(selected_, 0, count - 1);

    // The gradient, sampled per column so that constant and ease read as they evaluate.
    const float width = std::max(60.0f, ImGui::GetContentRegionAvail().x), height = 26.0f, marker = 7.0f;
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const int columns = static_cast<int>(width / 2);
    for (int x = 0; x < columns; ++x) {
        const double t = (x + 0.5) / columns;
        const float x0 = at.x + width * float(x) / float(columns), x1 = at.x + width * float(x + 1) / float(columns);
        dl->AddRectFilled({x0, at.y}, {x1, at.y + height}, toColor(rampColor(stops, mode, t)));
    }
    dl->AddRect(at, {at.x + width, at.y + height}, IM_COL32(90, 90, 100, 255));
    ImGui::Dummy({width, height});

    // The stops: drag a marker along the bar (kept between its neighbours), click it to pick it.
    const ImVec2 row = ImGui::GetCursorScreenPos();
    for (int i = 0; i < count; ++i) {
        const float x = at.x + float(stops[static_cast<std::size_t>(i)].position) * width;
        ImGui::SetCursorScreenPos({x - marker, row.y});
        ImGui::PushID(i);
        ImGui::InvisibleButton("##stop", {2 * marker, 2 * marker});
        if (ImGui::IsItemActivated()) selected_ = i;
        if (ImGui::IsItemActive() && ImGui::GetIO().MouseDelta.x != 0.0f) {
            const double lo = i > 0 ? stops[static_cast<std::size_t>(i - 1)].position : 0.0;
            const double hi = i + 1 < count ? stops[static_cast<std::size_t>(i + 1)].position : 1.0;
            const double moved = std::clamp(double(ImGui::GetIO().MousePos.x - at.x) / width, lo, hi);
            edit(node.id, {{slot("position", i), ParamValue::makeFloat(moved)}}, "Move ramp stop");
        }
        if (ImGui::IsItemDeactivated()) doc_.closeMerge();
        ImGui::PopID();
        const ImU32 edge = i == selected_ ? IM_COL32(255, 255, 255, 255) : IM_COL32(120, 120, 130, 255);
        dl->AddTriangleFilled({x, row.y}, {x - marker, row.y + 2 * marker}, {x + marker, row.y + 2 * marker}, toColor(stops[static_cast<std::size_t>(i)].color));
        dl->AddTriangle({x, row.y}, {x - marker, row.y + 2 * marker}, {x + marker, row.y + 2 * marker}, edge, i == selected_ ? 2.0f : 1.0f);
    }
    ImGui::SetCursorScreenPos({row.x, row.y + 2 * marker + 4});

    // Add a stop in the widest gap (its colour the ramp's there), or remove the picked one.
    if (count < 8 && ImGui::Button("+ stop")) {
        std::size_t gap = 0;
        for (std::size_t i = 1; i + 1 < stops.size(); ++i)
            if (stops[i + 1].position - stops[i].position > stops[gap + 1].position - stops[gap].position) gap = i;
        const double t = 0.5 * (stops[gap].position + stops[gap + 1].position);
        stops.insert(stops.begin() + long(gap) + 1, RampStop{t, rampColor(stops, mode, t)});
        std::vector<std::pair<std::string, ParamValue>> values{{"stops", ParamValue::makeInt(count + 1)}};
        for (int i = 0; i <= count; ++i) {
            const RampStop& s = stops[static_cast<std::size_t>(i)];
            values.push_back({slot("position", i), ParamValue::makeFloat(s.position)});
            values.push_back({slot("color", i), ParamValue::makeColor(s.color[0], s.color[1], s.color[2])});
        }
        edit(node.id, std::move(values), "Add ramp stop");
        selected_ = int(gap) + 1;
    }
    ImGui::SameLine();
    if (count > 2 && ImGui::Button("- stop")) {
        stops.erase(stops.begin() + selected_);
        std::vector<std::pair<std::string, ParamValue>> values{{"stops", ParamValue::makeInt(count - 1)}};
        for (int i = 0; i + 1 < count; ++i) {
            const RampStop& s = stops[static_cast<std::size_t>(i)];
            values.push_back({slot("position", i), ParamValue::makeFloat(s.position)});
            values.push_back({slot("color", i), ParamValue::makeColor(s.color[0], s.color[1], s.color[2])});
        }
        edit(node.id, std::move(values), "Remove ramp stop");
        selected_ = std::max(0, selected_ - 1);
    }
    ImGui::SameLine();
    float c[3] = {float(stops[static_cast<std::size_t>(selected_)].color[0]), float(stops[static_cast<std::size_t>(selected_)].color[1]),
                  float(stops[static_cast<std::size_t>(selected_)].color[2])};
    if (static_cast<std::size_t>(selected_) < stops.size() &&
        ImGui::ColorEdit3(("stop " + std::to_string(selected_ + 1)).c_str(), c, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_NoInputs))
        edit(node.id, {{slot("color", selected_), ParamValue::makeColor(c[0], c[1], c[2])}}, "Ramp stop colour");
    if (ImGui::IsItemDeactivated()) doc_.closeMerge();
    ImGui::Separator();
}

void RampWidgets::drawFloatCurve(const Node& node, const NodeDef&) {
    const Graph& g = doc_.graph();
    const int count = std::clamp(g.param(node, "points").asInt(), 2, 8);
    std::vector<CurvePoint> points;
    for (int i = 0; i < count; ++i) {
        const auto& v = g.param(node, slot("point", i)).number;
        points.push_back({v[0], v[1]});
    }
    // The plot's box: the points' extent, a little padded.
    double x0 = points.front().x, x1 = points.back().x, y0 = points[0].y, y1 = points[0].y;
    for (const CurvePoint& p : points) y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    const double padX = std::max(1e-3, 0.05 * (x1 - x0)), padY = std::max(1e-3, 0.1 * (y1 - y0));
    x0 -= padX, x1 += padX, y0 -= padY, y1 += padY;
    const float width = std::max(60.0f, ImGui::GetContentRegionAvail().x), height = std::min(160.0f, width * 0.6f);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    auto toScreen = [&](double x, double y) {
        return ImVec2{at.x + float((x - x0) / (x1 - x0)) * width, at.y + height - float((y - y0) / (y1 - y0)) * height};
    };
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(at, {at.x + width, at.y + height}, IM_COL32(28, 28, 32, 255));
    dl->AddRect(at, {at.x + width, at.y + height}, IM_COL32(90, 90, 100, 255));
    ImVec2 previous = toScreen(x0, curveValue(points, x0));
    for (int i = 1; i <= 96; ++i) {
        const double x = x0 + (x1 - x0) * i / 96.0;
        const ImVec2 q = toScreen(x, curveValue(points, x));
        dl->AddLine(previous, q, IM_COL32(230, 230, 235, 255), 1.5f);
        previous = q;
    }
    ImGui::Dummy({width, height});
    const ImVec2 after = ImGui::GetCursorScreenPos();
    selected_ = std::clamp(selected_, 0, count - 1);
    for (int i = 0; i < count; ++i) {
        const ImVec2 q = toScreen(points[static_cast<std::size_t>(i)].x, points[static_cast<std::size_t>(i)].y);
        ImGui::SetCursorScreenPos({q.x - 6, q.y - 6});
        ImGui::PushID(i);
        ImGui::InvisibleButton("##point", {12, 12});
        if (ImGui::IsItemActivated()) selected_ = i;
        const ImVec2 delta = ImGui::GetIO().MouseDelta;
        if (ImGui::IsItemActive() && (delta.x != 0.0f || delta.y != 0.0f)) {
            // x stays strictly between the neighbours' (validation's rule), y is free.
            const double gapX = 1e-4 * (x1 - x0);
            const double lo = i > 0 ? points[static_cast<std::size_t>(i - 1)].x + gapX : -100.0;
            const double hi = i + 1 < count ? points[static_cast<std::size_t>(i + 1)].x - gapX : 100.0;
            const ImVec2 m = ImGui::GetIO().MousePos;
            const double x = std::clamp(x0 + double(m.x - at.x) / width * (x1 - x0), lo, hi);
            const double y = std::clamp(y0 + double(at.y + height - m.y) / height * (y1 - y0), -100.0, 100.0);
            edit(node.id, {{slot("point", i), ParamValue::makeVec2(x, y)}}, "Move curve point");
        }
        if (ImGui::IsItemDeactivated()) doc_.closeMerge();
        ImGui::PopID();
        dl->AddCircleFilled(q, 4.5f, i == selected_ ? IM_COL32(255, 200, 80, 255) : IM_COL32(200, 200, 210, 255));
    }
    ImGui::SetCursorScreenPos(after);
    if (count < 8 && ImGui::Button("+ point")) {
        // A new point on the curve, midway along the widest gap.
        std::size_t gap = 0;
        for (std::size_t i = 1; i + 1 < points.size(); ++i)
            if (points[i + 1].x - points[i].x > points[gap + 1].x - points[gap].x) gap = i;
        const double x = 0.5 * (points[gap].x + points[gap + 1].x);
        points.insert(points.begin() + long(gap) + 1, CurvePoint{x, curveValue(points, x)});
        std::vector<std::pair<std::string, ParamValue>> values{{"points", ParamValue::makeInt(count + 1)}};
        for (int i = 0; i <= count; ++i) values.push_back({slot("point", i), ParamValue::makeVec2(points[static_cast<std::size_t>(i)].x, points[static_cast<std::size_t>(i)].y)});
        edit(node.id, std::move(values), "Add curve point");
    }
    ImGui::SameLine();
    if (count > 2 && ImGui::Button("- point")) {
        points.erase(points.begin() + selected_);
        std::vector<std::pair<std::string, ParamValue>> values{{"points", ParamValue::makeInt(count - 1)}};
        for (int i = 0; i + 1 < count; ++i) values.push_back({slot("point", i), ParamValue::makeVec2(points[static_cast<std::size_t>(i)].x, points[static_cast<std::size_t>(i)].y)});
        edit(node.id, std::move(values), "Remove curve point");
        selected_ = std::max(0, selected_ - 1);
    }
    ImGui::Separator();
}

}  // namespace relevo::editor
