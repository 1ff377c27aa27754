// The graph the preview draws: the document's, or — while a node is previewed (Ctrl+Shift+click,
// NodeCanvas::previewedNode) — its viewer graph (core/viewer_graph.h), with a caption saying which.
#pragma once
#include <optional>
#include <string>

#include "core/node_def.h"
#include "core/viewer_graph.h"

namespace relevo::editor {

struct PreviewedGraph {
    Graph graph;
    std::string caption;  // empty while the material itself is shown
};

inline PreviewedGraph previewedGraph(const Graph& document, std::optional<NodeId> node) {
    if (!node) return {document, {}};
    const Node* n = document.findNode(*node);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    const std::string name = def ? def->title + " #" + std::to_string(*node) : "node " + std::to_string(*node);
    Result<Graph> viewed = viewerGraph(document, *node);
    if (!viewed) return {document, "cannot preview " + name + ": " + viewed.error().message + "; showing the material"};
    return {std::move(*viewed), "previewing " + name + " (Ctrl+Shift+click it again for the material)"};
}

}  // namespace relevo::editor
