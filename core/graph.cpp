// Graph bookkeeping: lookups, ids and defaults.
#include "core/graph.h"

#include <algorithm>
#include <utility>

#include "core/limits.h"
#include "core/node_def.h"
#include "core/settings_table.h"

namespace relevo {

const Node* Graph::findNode(NodeId id) const {
    auto it = std::find_if(nodes.begin(), nodes.end(), [id](const Node& n) { return n.id == id; });
    return it == nodes.end() ? nullptr : &*it;
}

Node* Graph::findNode(NodeId id) { return const_cast<Node*>(std::as_const(*this).findNode(id)); }

NodeId Graph::nextFreeId() const {
    NodeId id = 0;
    for (const Node& n : nodes) id = std::max(id, n.id);
    return id + 1;
}

Status Graph::roomFor(std::size_t count) const {
    if (count <= limits::kNodes && nodes.size() <= limits::kNodes - count) return {};
    return Diagnostic::error(ErrorCode::Limit, std::to_string(nodes.size()) + " nodes and " + std::to_string(count) +
                                                   " more would pass the limit of " + std::to_string(limits::kNodes) + " nodes");
}

std::vector<NodeId> Graph::newIds(std::size_t count) const {
    if (!roomFor(count)) return {};
    std::vector<NodeId> out;
    for (NodeId id = nextFreeId(); out.size() < count && id <= limits::kMaxNodeId; ++id) out.push_back(id);
    if (out.size() == count) return out;
    // Counting up would pass kMaxNodeId: the lowest ids not in use instead (always enough of them,
    // kNodes being far below it).
    out.clear();
    std::vector<NodeId> used;
    for (const Node& n : nodes) used.push_back(n.id);
    std::sort(used.begin(), used.end());
    for (NodeId id = 1; out.size() < count && id <= limits::kMaxNodeId; ++id)
        if (!std::binary_search(used.begin(), used.end(), id)) out.push_back(id);
    return out.size() == count ? out : std::vector<NodeId>{};
}

NodeId Graph::addNode(std::string type) {
    const std::vector<NodeId> ids = newIds(1);
    if (ids.empty()) return 0;
    Node node;
    node.id = ids.front();
    node.type = std::move(type);
    if (const NodeDef* def = findNodeDef(node.type))
        for (const ParamDef& p : def->params) node.params[p.name] = p.defaultValue;
    nodes.push_back(std::move(node));
    return nodes.back().id;
}

ParamValue Graph::param(const Node& node, std::string_view name) const {
    if (auto it = node.params.find(std::string(name)); it != node.params.end()) return it->second;
    if (const NodeDef* def = findNodeDef(node.type))
        if (int i = def->paramIndex(name); i >= 0) return def->params[static_cast<std::size_t>(i)].defaultValue;
    return {};
}

// The names are the settings table's (core/settings_table.cpp), the one list of them.
std::string_view surfaceName(SurfaceKind s) {
    const SettingDef& d = settingDef("surface");
    const SettingChoice* c = d.choiceOf(static_cast<int>(s));
    return c ? c->name : d.choices.front().name;
}

std::vector<std::string> surfaceNames() {
    std::vector<std::string> names;
    for (const SettingChoice& c : settingDef("surface").choices) names.emplace_back(c.name);
    return names;
}

bool parseSurface(std::string_view name, SurfaceKind& out) {
    const SettingChoice* c = settingDef("surface").choice(name);
    if (c) out = static_cast<SurfaceKind>(c->value);
    return c != nullptr;
}

std::string_view tessModeName(TessMode m) {
    const SettingChoice* c = settingDef("tessellation").choiceOf(static_cast<int>(m));
    return c ? c->name : "uniform";
}

bool parseTessMode(std::string_view name, TessMode& out) {
    const SettingChoice* c = settingDef("tessellation").choice(name);
    if (c) out = static_cast<TessMode>(c->value);
    return c != nullptr;
}

}  // namespace relevo
