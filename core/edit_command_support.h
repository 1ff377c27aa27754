// What the edit command files (core/edit_commands.cpp, core/canvas_commands.cpp) share.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "core/graph.h"
#include "core/result.h"

namespace relevo {

inline std::string countNodes(std::size_t n) { return std::to_string(n) + (n == 1 ? " node" : " nodes"); }

// "node 3" for one node, "2 nodes" for more: for History.
inline std::string nodesNamed(const std::set<NodeId>& nodes) {
    return nodes.size() == 1 ? "node " + std::to_string(*nodes.begin()) : countNodes(nodes.size());
}

// Ok when every node is in the graph; else an Edit error naming the first that is not.
inline Status nodesExist(const Graph& graph, const std::set<NodeId>& nodes) {
    for (NodeId id : nodes)
        if (!graph.findNode(id)) return Diagnostic::error(ErrorCode::Edit, "no node " + std::to_string(id));
    return {};
}

// A command that makes nodes says which (createdNodes, for the selection after it).
class CreatesNodes {
public:
    virtual ~CreatesNodes() = default;
    virtual std::vector<NodeId> created() const = 0;
};

}  // namespace relevo
