// The widget of one numeric parameter value, chosen by its type and range: the inspector's rows and
// the inline values drawn on the canvas's nodes share it, so both edit within the loader's limits.
#pragma once
#include "core/graph.h"
#include "core/node_def.h"

namespace relevo::editor {

// Whether a parameter has a row of its own: not an entry of a list past the node's count of entries
// in use (ParamDef::listSlot).
inline bool paramInUse(const Graph& graph, const Node& node, const NodeDef& def, const ParamDef& param) {
    return param.listSlot < 0 || def.listCount < 0 ||
           param.listSlot < graph.param(node, def.params[static_cast<std::size_t>(def.listCount)].name).asInt();
}

// Draws the widget (label as ImGui labels go: "##id" hides it) and returns true when the value changed.
// `components` narrows a Vec3 to the first 1 or 2 fields (a generic input resolved to float or vec2:
// editing the one shown field sets all three, so the value stays a splat). Strings are not numeric:
// the inspector draws them itself (false here).
// compact: a colour is a swatch that opens a picker (no per-channel fields), for a node's row.
bool numericParamWidget(const char* label, const ParamDef& def, ParamValue& value, int components = 0, bool compact = false);

}  // namespace relevo::editor
