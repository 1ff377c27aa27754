// The inspector's drawn editors for nodes whose parameters are a list (NodeDef::editor): a colour
// ramp's gradient with draggable stops, a float curve's plot with draggable points. They edit the
// same numbered parameters as the rows below them, through commands (one undo step per gesture).
#pragma once
#include "app/editor/document.h"
#include "app/editor/editor_log.h"

namespace relevo::editor {

class RampWidgets {
public:
    RampWidgets(Document& document, EditorLog& log) : doc_(document), log_(log) {}
    // Draws the node's widget, if its type has one.
    void draw(const Node& node);

private:
    void drawColorRamp(const Node& node, const NodeDef& def);
    void drawFloatCurve(const Node& node, const NodeDef& def);
    void edit(NodeId node, std::vector<std::pair<std::string, ParamValue>> values, const std::string& what);

    Document& doc_;
    EditorLog& log_;
    NodeId selectedNode_ = 0;
    int selected_ = 0;  // the stop or point last clicked
};

}  // namespace relevo::editor
