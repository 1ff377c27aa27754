// Arrange: the selected nodes (or all) laid out in columns by their distance from the output, each
// column stacked with the nodes' real heights (rows and preview), in the order that keeps links
// short; one undoable move. Also what Relevo's shipped presets were laid out with.
#include <algorithm>
#include <map>
#include <vector>

#include "app/editor/canvas_layout.h"
#include "app/editor/node_canvas.h"

namespace relevo::editor {
using namespace canvas;

void NodeCanvas::arrange() {
    const Graph& g = doc_.graph();
    std::set<NodeId> nodes;  // the selected nodes this level draws (a group's box keeps its own layout)
    for (NodeId id : selection_)
        if (shown(id)) nodes.insert(id);
    if (selection_.empty())
        for (const Node& n : g.nodes)
            if (shown(n.id)) nodes.insert(n.id);
    if (nodes.empty()) return;
    // Column: the longest path from the node to a node with no consumer among them (0 at the right).
    std::map<NodeId, int> column;
    for (NodeId id : nodes) column[id] = 0;
    for (std::size_t pass = 0; pass < nodes.size(); ++pass) {
        bool moved = false;
        for (const Link& l : g.links)
            if (nodes.count(l.from.node) && nodes.count(l.to.node) && column[l.from.node] < column[l.to.node] + 1 && column[l.to.node] < 64) {
                column[l.from.node] = column[l.to.node] + 1;
                moved = true;
            }
        if (!moved) break;
    }
    int columns = 0;
    for (const auto& [id, c] : column) columns = std::max(columns, c + 1);
    // Where the arranged block starts: the top left of the nodes as they are.
    double x0 = 1e300, y0 = 1e300;
    for (NodeId id : nodes) {
        const CanvasPoint p = nodePosition(id);
        x0 = std::min(x0, p[0]);
        y0 = std::min(y0, p[1]);
    }
    // Right to left: each column ordered by the mean row of the inputs its nodes feed (the output's
    // column by the current order), then stacked.
    constexpr double kColumnGap = 70.0, kRowGap = 24.0;
    std::map<NodeId, double> rank;  // a node's vertical order key within its column
    std::map<NodeId, CanvasPoint> placed;
    for (int c = 0; c < columns; ++c) {
        std::vector<NodeId> here;
        for (NodeId id : nodes)
            if (column[id] == c) here.push_back(id);
        for (NodeId id : here) {
            double sum = 0;
            int count = 0;
            for (const Link& l : g.links)
                if (l.from.node == id && rank.count(l.to.node)) {
                    const Node* to = g.findNode(l.to.node);
                    const NodeDef* def = to ? findNodeDef(to->type) : nullptr;
                    sum += rank[l.to.node] + (def ? 0.01 * def->inputIndex(l.to.pin) : 0.0);
                    ++count;
                }
            rank[id] = count ? sum / count : nodePosition(id)[1] * 1e-6;
        }
        std::stable_sort(here.begin(), here.end(), [&](NodeId a, NodeId b) { return rank[a] < rank[b]; });
        double y = y0;
        const double x = x0 + double(columns - 1 - c) * (kNodeWidth + kColumnGap);
        for (std::size_t i = 0; i < here.size(); ++i) {
            const Node* n = g.findNode(here[i]);
            const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
            if (!def) continue;
            placed[here[i]] = {x, y};
            rank[here[i]] = double(i);
            y += boxHeight(*n, *def) + kRowGap;
        }
    }
    run(makeMoveNodes(std::move(placed)));
}

}  // namespace relevo::editor
