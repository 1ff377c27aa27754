// Graph bookkeeping: lookups, ids and defaults.
#include "core/graph.h"

#include <algorithm>
#include <utility>

#include "core/node_def.h"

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

NodeId Graph::addNode(std::string type) {
    Node node;
    node.id = nextFreeId();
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

std::string_view surfaceName(SurfaceKind s) {
    switch (s) {
        case SurfaceKind::Sphere: return "sphere";
        case SurfaceKind::Cylinder: return "cylinder";
        case SurfaceKind::Torus: return "torus";
        case SurfaceKind::Plane: return "plane";
    }
    return "sphere";
}

bool parseSurface(std::string_view name, SurfaceKind& out) {
    for (SurfaceKind s : {SurfaceKind::Sphere, SurfaceKind::Cylinder, SurfaceKind::Torus, SurfaceKind::Plane})
        if (surfaceName(s) == name) {
            out = s;
            return true;
        }
    return false;
}

std::string_view tessModeName(TessMode m) { return m == TessMode::Uniform ? "uniform" : "adaptive"; }

bool parseTessMode(std::string_view name, TessMode& out) {
    for (TessMode m : {TessMode::Uniform, TessMode::Adaptive})
        if (tessModeName(m) == name) {
            out = m;
            return true;
        }
    return false;
}

}  // namespace relevo
