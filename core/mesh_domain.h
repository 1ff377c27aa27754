// Where a point of a displaced triangle mesh can be, for the graph's interval analysis
// (core/bounds.h): the box of its positions, uvs and displacement directions, and how fast uv and
// the direction change per object unit moved over the mesh.
#pragma once
#include "core/bounds.h"
#include "core/mesh.h"

namespace relevo {

// Every point the mesh program evaluates the graph at (a barycentric mix of a triangle's corners,
// the direction normalised) lies in the boxes; uvRate and normalRate bound the change over every
// triangle (infinite where a triangle's directions are too far apart to bound the normalisation).
BoundsDomain meshDomain(const TriangleMesh& mesh);

}  // namespace relevo
