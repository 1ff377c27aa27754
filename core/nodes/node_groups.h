// The node types beyond the thesis's, one file per group. buildLibrary (core/node_library.cpp) adds
// each group to the table; each file builds its definitions with core/node_builders.h.
#pragma once
#include <vector>

#include "core/node_def.h"

namespace relevo {

void addShapingNodes(std::vector<NodeDef>& lib);       // core/nodes/shaping_nodes.cpp
void addVectorMathNodes(std::vector<NodeDef>& lib);    // core/nodes/vector_math_nodes.cpp
void addPatternNodes(std::vector<NodeDef>& lib);       // core/nodes/pattern_nodes.cpp
void addColorNodes(std::vector<NodeDef>& lib);         // core/nodes/color_nodes.cpp
void addGradientNoiseNodes(std::vector<NodeDef>& lib); // core/nodes/gradient_noise_nodes.cpp
void addCellularNodes(std::vector<NodeDef>& lib);      // core/nodes/cellular_nodes.cpp
void addRampNodes(std::vector<NodeDef>& lib);          // core/nodes/ramp_nodes.cpp

}  // namespace relevo
