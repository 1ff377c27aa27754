// The inspector: the selected node's parameters and the material settings, generated from the node
// definitions (no per-node-type code). Edits go through commands; a slider drag is one undo step.
#pragma once
#include <set>
#include <string>

#include "app/editor/document.h"
#include "app/editor/editor_log.h"
#include "app/editor/ramp_widgets.h"

namespace relevo::editor {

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
    bool filePicker(std::string& path);
    void after(bool edited, bool released);

    Document& doc_;
    EditorLog& log_;
    RampWidgets ramps_;
    std::string browseDir_;
};

}  // namespace relevo::editor
