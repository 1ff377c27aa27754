#include "core/graph_cost.h"

#include <map>
#include <vector>

namespace relevo {

namespace {

// Perlin evaluations of one node per sample: its definition's count, times its octaves for a fractal.
int noiseEvaluationsOf(const Graph& graph, const Node& node, const NodeDef& def) {
    int perOctave = def.noiseEvaluations;
    if (def.noiseCost) {
        std::vector<ParamValue> params;
        params.reserve(def.params.size());
        for (const ParamDef& p : def.params) params.push_back(graph.param(node, p.name));
        perOctave = def.noiseCost(params);
    }
    if (perOctave == 0) return 0;
    if (!def.octaveLoop) return perOctave;
    return perOctave * static_cast<int>(graph.param(node, "octaves").number[0]);
}

}  // namespace

GraphCost graphCost(const Graph& graph, const ValidatedGraph& validated) {
    // The inputs of each node, from sourceOf (input pin → output pin), to walk back from the output.
    std::map<NodeId, std::vector<NodeId>> inputsOf;
    for (const auto& [to, from] : validated.sourceOf) inputsOf[to.node].push_back(from.node);
    GraphCost cost;
    std::map<NodeId, bool> seen;
    std::vector<NodeId> stack{validated.outputNode};
    while (!stack.empty()) {
        const NodeId id = stack.back();
        stack.pop_back();
        if (seen[id]) continue;
        seen[id] = true;
        const Node* node = graph.findNode(id);
        const NodeDef* def = node ? findNodeDef(node->type) : nullptr;
        if (!def) continue;
        ++cost.nodes;
        cost.noiseEvaluations += noiseEvaluationsOf(graph, *node, *def);
        for (NodeId input : inputsOf[id]) stack.push_back(input);
    }
    return cost;
}

}  // namespace relevo
