// "Preview this node in 3D" (Blender's Ctrl+Shift+click): the graph with its output reading one
// node's value instead, so the preview shows what that node computes on the surface.
#pragma once
#include "core/graph.h"
#include "core/result.h"

namespace relevo {

// The graph with the material output linked from node's first output: a float becomes the
// displacement, a vec3 the base colour (the displacement stays). An error (Edit) for the output
// node itself, a node without outputs or of a vec2 output, or a graph that is not valid.
Result<Graph> viewerGraph(const Graph& graph, NodeId node);

}  // namespace relevo
