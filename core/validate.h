// Graph validation: reports every problem with its node id, and on success gives the deterministic
// evaluation order and the concrete type of every pin — what the evaluator and code generator need.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/graph.h"
#include "core/node_def.h"
#include "core/result.h"

namespace relevo {

struct ValidatedGraph {
    Diagnostics diagnostics;
    bool ok = false;                         // no errors
    std::vector<NodeId> order;               // topological; ties broken by smaller id first
    std::map<NodeId, PinType> genericTypes;  // resolved type of each node's generic pins
    std::map<PinRef, PinRef> sourceOf;       // input pin → the output pin linked into it
    NodeId outputNode = -1;

    // The concrete type of a pin of a node in the graph.
    PinType pinType(const Node& node, const PinDef& pin) const;
};

ValidatedGraph validate(const Graph& graph);

// Checks one parameter value against its definition: ok, or the problem (ParamRange; Limit for a
// string too long, Schema for a value of another type) with no location. Shared by the preset loader
// (which adds the JSON pointer) and validation of edited graphs.
Status checkParamValue(const ParamDef& def, const ParamValue& value);

// Checks that concern several parameters of one node (e.g. remap's inMin ≠ inMax).
std::vector<std::string> checkNodeParams(const NodeDef& def, const Node& node, const Graph& graph);

}  // namespace relevo
