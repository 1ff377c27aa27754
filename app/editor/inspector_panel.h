// The inspector: the selected node's parameters and the material settings, generated from the node
// definitions (no per-node-type code). Edits go through commands; a slider drag is one undo step.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "app/editor/document.h"
#include "app/editor/editor_log.h"
#include "app/editor/ramp_widgets.h"

namespace relevo::editor {

// An exposed parameter (a `parameter` node) as the Exposed parameters section shows it: its name,
// value and the range its author gave it, in the graph's node order.
struct ExposedParameter {
    NodeId node;
    std::string name;
    double value, min, max;
};
std::vector<ExposedParameter> exposedParameters(const Graph& graph);

class InspectorPanel {
public:
    InspectorPanel(Document& document, EditorLog& log) : doc_(document), log_(log), ramps_(document, log) {}
    void draw(const std::set<NodeId>& selection);

    // The code path of every widget (and of scripts): while an edit is open, edits of the same
    // parameter merge into one step; endEdit() closes it (the widget was released).
    Status editParam(NodeId node, const std::string& param, ParamValue value);
    Status editSettings(const MaterialSettings& settings, const std::string& what);
    void endEdit() { doc_.closeMerge(); }

private:
    void drawNode(const Node& node);
    bool isLinked(NodeId node, const std::string& input) const;
    void drawSettings();
    void drawExposedParameters();
    bool filePicker(std::string& path);
    void after(bool edited, bool released);

    Document& doc_;
    EditorLog& log_;
    RampWidgets ramps_;
    std::string browseDir_;
};

}  // namespace relevo::editor
