// Triangle meshes made in code for the renderer's tests, complete as the mesh loaders deliver them
// (normals, uvs, tangents, shared displacement directions), independent of any file format.
#pragma once
#include "core/mesh.h"

namespace relevo::render_test {

// The unit sphere as the parametric sphere maps it (core/surface.h: u along the meridian from the
// +z pole, v around), rings × segments quads split in two. The seam at v = 0 / 1 and the poles have
// split vertices (their uvs differ) at bit-identical positions with identical directions.
// tiltSeamDirections turns the directions of the seam's v = 1 copies across the seam, as a loader that
// did not share them would leave them, so a test can see the crack that opens.
TriangleMesh uvSphereMesh(int rings, int segments, bool tiltSeamDirections = false);

// The mesh's triangles whose centre (of a mesh about the origin with radius about 1) lies on the
// side facing towardsEye, a little past the silhouette: an open shell whose rim hides behind its
// front, so background shows through any crack (a closed one would show its far side there).
TriangleMesh facingHalf(const TriangleMesh& mesh, const glm::vec3& towardsEye);

// The square [-1, 1]² at z = 0 facing +z, n × n quads, uv = (x, y) / 2 + ½ (the parametric
// plane's mapping at size 2).
TriangleMesh planeMesh(int n);

}  // namespace relevo::render_test
