// Random parameters made valid for nodes whose parameters hold a list (ParamDef::listSlot): the
// entries ordered by their first component, as validation requires (a ramp's positions non-decreasing,
// a curve's x strictly increasing).
#pragma once
#include "core/graph.h"

namespace relevo::test {

void orderListParams(Graph& graph, NodeId node);

}  // namespace relevo::test
