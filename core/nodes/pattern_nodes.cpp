// Pattern node types (core/nodes/node_groups.h).
#include "core/node_builders.h"
#include "core/nodes/node_groups.h"

namespace relevo {

using namespace node_builders;

void addPatternNodes(std::vector<NodeDef>&) {}

}  // namespace relevo
