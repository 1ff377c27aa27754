// The node canvas's layout: sizes in canvas units and the small vector helpers its files share.
#pragma once
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/editor/param_widgets.h"
#include "core/graph.h"
#include "core/node_def.h"

namespace relevo::editor::canvas {

inline constexpr double kNodeWidth = 180.0;
inline constexpr double kTitleHeight = 24.0;
inline constexpr double kRowHeight = 20.0;
inline constexpr double kPinRadius = 5.0;
// A node preview's side in canvas units: at zoom 1 one texel per pixel (ThumbnailRenderer::kSize).
inline constexpr double kThumbnailSide = 64.0;
inline constexpr double kThumbnailPad = 6.0;
inline constexpr double kGridStep = 32.0;
inline constexpr double kFramePad = 16.0;  // between a new frame and the nodes it is made around
inline constexpr double kMinZoom = 0.2, kMaxZoom = 3.0;

// A reroute is drawn narrow: a bend in a link, its two pins and a short title.
inline constexpr double kRerouteWidth = 72.0;
inline double nodeWidth(const Node& node) { return node.type == "reroute" ? kRerouteWidth : kNodeWidth; }

inline float f(double x) { return static_cast<float>(x); }
inline ImVec2 add(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
inline ImVec2 sub(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
inline float length(ImVec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

// Rows as Blender lays them out: the outputs, then the inputs (each with room for its inline value),
// then the parameters that are not inputs' values.
inline std::size_t shownParamCount(const Graph& graph, const Node& node, const NodeDef& def) {
    return static_cast<std::size_t>(std::count_if(def.params.begin(), def.params.end(), [&](const ParamDef& p) {
        return !p.inputValue && paramInUse(graph, node, def, p);
    }));
}
inline double nodeHeight(const Graph& graph, const Node& node, const NodeDef& def) {
    const std::size_t rows = def.inputs.size() + def.outputs.size() + shownParamCount(graph, node, def);
    return kTitleHeight + double(rows) * kRowHeight + 6.0;
}
inline double now() { return ImGui::GetTime(); }
inline bool keyPressed(int key) { return ImGui::IsKeyPressed(key, false); }

}  // namespace relevo::editor::canvas
