// Ordering a node's list parameters (tests/support/list_params.h).
#include "tests/support/list_params.h"

#include <algorithm>
#include <vector>

#include "core/node_def.h"

namespace relevo::test {

void orderListParams(Graph& graph, NodeId id) {
    Node& node = *graph.findNode(id);
    const NodeDef& def = *findNodeDef(node.type);
    std::vector<const ParamDef*> keys;  // each entry's first parameter (a position, a point)
    for (const ParamDef& p : def.params)
        if (p.listSlot >= 0 && (p.type == ParamType::Float || p.type == ParamType::Vec2) &&
            std::none_of(keys.begin(), keys.end(), [&](const ParamDef* k) { return k->listSlot == p.listSlot; }))
            keys.push_back(&p);
    std::vector<double> firsts;
    for (const ParamDef* k : keys) firsts.push_back(graph.param(node, k->name).number[0]);
    std::sort(firsts.begin(), firsts.end());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        ParamValue v = graph.param(node, keys[i]->name);
        // Points need x strictly increasing: spread equal ones (within the parameter's range).
        if (keys[i]->type == ParamType::Vec2 && i > 0) firsts[i] = std::max(firsts[i], firsts[i - 1] + 0.05);
        v.number[0] = std::min(firsts[i], keys[i]->max - 0.05 * double(keys.size() - 1 - i));
        node.params[keys[i]->name] = v;
    }
}

}  // namespace relevo::test
