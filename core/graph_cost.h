// What one evaluation of a validated graph costs, counted before anything is compiled or drawn: every
// program evaluates the graph once per sample (TES vertex, fragment, bake texel, Newton step), so
// this is the factor a graph multiplies every frame by. Validation refuses graphs above the limits in
// core/limits.h (docs/LIMITS.md, "Graph cost"), which keeps every valid graph inside a bounded compile
// and frame time on every driver.
#pragma once
#include "core/graph.h"
#include "core/validate.h"

namespace relevo {

struct GraphCost {
    int nodes = 0;             // nodes the output depends on: what one sample evaluates
    int noiseEvaluations = 0;  // Perlin noise evaluations per sample, each octave of a fractal counted
};

// Requires a cycle-free graph with an output node (validated.outputNode and sourceOf set).
GraphCost graphCost(const Graph& graph, const ValidatedGraph& validated);

}  // namespace relevo
