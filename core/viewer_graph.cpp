#include "core/viewer_graph.h"

#include <algorithm>

#include "core/node_def.h"
#include "core/validate.h"

namespace relevo {

Result<Graph> viewerGraph(const Graph& graph, NodeId node) {
    const ValidatedGraph validated = validate(graph);
    if (!validated.ok) return Diagnostic::error(ErrorCode::Edit, "the graph is not valid, so no node of it can be previewed");
    const Node* n = graph.findNode(node);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    if (!def) return Diagnostic::error(ErrorCode::Edit, "no node " + std::to_string(node));
    if (node == validated.outputNode) return Diagnostic::error(ErrorCode::Edit, "the material output is what the preview shows already");
    if (def->outputs.empty()) return Diagnostic::error(ErrorCode::Edit, def->title + " has no output to preview");
    const PinDef& out = def->outputs.front();
    const PinType type = validated.pinType(*n, out);
    if (type != PinType::Float && type != PinType::Vec3)
        return Diagnostic::error(ErrorCode::Edit, def->title + " #" + std::to_string(node) + "'s " + out.name +
                                                      " is a vec2: split it to preview one component");
    const PinRef into{validated.outputNode, type == PinType::Float ? "displacement" : "base_color"};
    Graph viewed = graph;
    std::erase_if(viewed.links, [&](const Link& l) { return l.to == into; });
    viewed.links.push_back({{node, out.name}, into});
    return viewed;
}

}  // namespace relevo
