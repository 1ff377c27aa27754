// Numeric guards: warnings for parameters that the GPU's float32 cannot follow where the CPU's
// double can — remap spans that are zero (or subnormal) in float32 or whose scale overflows it, and
// divisions by a constant zero. Like the float32 precision warnings (core/float_precision.h) they
// are warnings: the material is valid, `relevo validate` prints them and exits 0. docs/LIMITS.md,
// "Numeric guards", gives the rules.
#pragma once
#include <map>
#include <vector>

#include "core/diagnostic.h"
#include "core/graph.h"
#include "core/node_def.h"

namespace relevo {

// Appends a warning for each problem of the graph to diagnostics; each names the node (nodeId), the
// parameter or input and has the JSON pointer of the node's entry (/nodes/N/params/NAME or /nodes/N).
// Meant for a graph that validated without errors (ids unique, links resolved); validate() calls it
// with its sourceOf (input → the output linked into it, muted nodes bypassed), and muted nodes, which
// are not evaluated, are not judged. The rules between a node's parameters are its definition's
// (NodeDef::paramWarnings); the rule on what a divide's b input is linked from is the graph's, here.
void appendNumericGuardWarnings(const Graph& graph, const std::map<PinRef, PinRef>& sourceOf, Diagnostics& diagnostics);

// remap's rule (its NodeDef::paramWarnings): inMax − inMin zero or subnormal in float32, or a scale
// (outMax − outMin) / (inMax − inMin) beyond float32's range; the warnings are about inMax.
void remapFloat32Warnings(double inMin, double inMax, double outMin, double outMax, std::vector<ParamWarning>& warnings);

}  // namespace relevo
