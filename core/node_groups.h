// Node groups (NodeGroup, core/preset.h): which group a node is in, the pins a group's box shows, and
// the checks that making a group, the loader and the group commands share. A group is editor state:
// the graph stays flat, so everything that reads the material ignores groups.
#pragma once
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/preset.h"

namespace relevo {

// The group `node` is in, by index into editor.groups; nullopt when it is in none.
std::optional<std::size_t> groupOf(const EditorState& editor, NodeId node);

// The pins a group's box shows, in order: its kept pins (NodeGroup::inputs/outputs), then each other
// member pin a link crosses the group's edge at (so no link ever ends out of sight). Pins of nodes
// no longer in the graph are left out.
struct GroupPins {
    std::vector<PinRef> inputs, outputs;
};
GroupPins groupPins(const Graph& graph, const NodeGroup& group);

// A new group of `nodes`, keeping as its pins the member pins that links cross its edge at now. An
// Edit error when there are no nodes, one is not in the graph or already in a group, or the preset
// holds limits::kEditorGroups groups.
Result<NodeGroup> makeNodeGroup(const Preset& preset, const std::set<NodeId>& nodes, std::string name);

// Why `groups` cannot stand for `graph`'s editor state — a member missing or in two groups, a pin
// that is not one of its group's members' pins, an empty group or name, too many groups — or
// nullopt when they can.
std::optional<std::string> groupsProblem(const Graph& graph, const std::vector<NodeGroup>& groups);

}  // namespace relevo
