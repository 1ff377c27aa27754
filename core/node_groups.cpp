#include "core/node_groups.h"

#include <algorithm>

#include "core/limits.h"
#include "core/node_def.h"

namespace relevo {
namespace {

bool isPin(const Graph& graph, const PinRef& pin, bool input) {
    const Node* n = graph.findNode(pin.node);
    const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
    return def && (input ? def->inputIndex(pin.pin) : def->outputIndex(pin.pin)) >= 0;
}

void addOnce(std::vector<PinRef>& pins, const PinRef& pin) {
    if (std::find(pins.begin(), pins.end(), pin) == pins.end()) pins.push_back(pin);
}

}  // namespace

std::optional<std::size_t> groupOf(const EditorState& editor, NodeId node) {
    for (std::size_t i = 0; i < editor.groups.size(); ++i)
        if (editor.groups[i].nodes.count(node)) return i;
    return std::nullopt;
}

GroupPins groupPins(const Graph& graph, const NodeGroup& group) {
    GroupPins pins;
    for (const PinRef& p : group.inputs)
        if (group.nodes.count(p.node) && isPin(graph, p, true)) addOnce(pins.inputs, p);
    for (const PinRef& p : group.outputs)
        if (group.nodes.count(p.node) && isPin(graph, p, false)) addOnce(pins.outputs, p);
    for (const Link& l : graph.links) {
        const bool from = group.nodes.count(l.from.node) > 0, to = group.nodes.count(l.to.node) > 0;
        if (to && !from && graph.findNode(l.to.node)) addOnce(pins.inputs, l.to);
        if (from && !to && graph.findNode(l.from.node)) addOnce(pins.outputs, l.from);
    }
    return pins;
}

Result<NodeGroup> makeNodeGroup(const Preset& preset, const std::set<NodeId>& nodes, std::string name) {
    if (nodes.empty()) return Diagnostic::error(ErrorCode::Edit, "select the nodes to group first");
    if (preset.editor.groups.size() >= limits::kEditorGroups)
        return Diagnostic::error(ErrorCode::Limit, "at most " + std::to_string(limits::kEditorGroups) + " groups");
    for (NodeId id : nodes) {
        if (!preset.graph.findNode(id)) return Diagnostic::error(ErrorCode::Edit, "no node " + std::to_string(id));
        if (auto g = groupOf(preset.editor, id))
            return Diagnostic::error(ErrorCode::Edit, "node " + std::to_string(id) + " is already in the group '" + preset.editor.groups[*g].name + "'");
    }
    NodeGroup group;
    group.name = std::move(name);
    group.nodes = nodes;
    const GroupPins pins = groupPins(preset.graph, group);
    group.inputs = pins.inputs;
    group.outputs = pins.outputs;
    return group;
}

std::optional<std::string> groupsProblem(const Graph& graph, const std::vector<NodeGroup>& groups) {
    if (groups.size() > limits::kEditorGroups) return "at most " + std::to_string(limits::kEditorGroups) + " groups";
    std::set<NodeId> seen;
    for (const NodeGroup& g : groups) {
        if (g.name.empty()) return std::string("a group needs a name");
        if (g.nodes.empty()) return "the group '" + g.name + "' has no nodes";
        for (NodeId id : g.nodes) {
            if (!graph.findNode(id)) return "the group '" + g.name + "' holds node " + std::to_string(id) + ", which is not in the graph";
            if (!seen.insert(id).second) return "node " + std::to_string(id) + " is in two groups";
        }
        for (int side = 0; side < 2; ++side)
            for (const PinRef& p : side == 0 ? g.inputs : g.outputs)
                if (!g.nodes.count(p.node) || !isPin(graph, p, side == 0))
                    return "the group '" + g.name + "' shows " + std::to_string(p.node) + "." + p.pin + ", which is not an " +
                           (side == 0 ? "input" : "output") + " of one of its nodes";
    }
    return std::nullopt;
}

}  // namespace relevo
