// Completing and checking a TriangleMesh (core/mesh.h): normals where a file has none, tangents,
// the shared displacement directions, the fit to the unit sphere and the checks every loaded mesh
// passes. Pure geometry, no file format (the readers are in app/mesh/).
//
// How close the tangents are to MikkTSpace (the reference normal-map bakers use): the same per-corner
// construction (the triangle's tangent and bitangent from its uv gradient, projected into the plane
// of the corner's vertex normal, weighted by the corner's angle, degenerate-uv triangles skipped) and
// the same convention (xyz along +u, w = ±1 with bitangent = w · cross(normal, xyz)). It is not a port:
// MikkTSpace also splits a vertex whose corners disagree in handedness (a uv mirror through a shared
// vertex) or in tangent direction by more than a threshold, and weights by the projected magnitudes;
// here such a vertex gets one averaged tangent and the handedness of its summed bitangent. On meshes
// whose uv islands are not mirrored through a vertex (the shipped ones) the results agree to within
// the averaging; a mirror seam that shares vertices can shade differently from a MikkTSpace bake.
#pragma once
#include <cstddef>

#include <glm/glm.hpp>

#include "core/mesh.h"
#include "core/result.h"

namespace relevo {

// Which vertices a computed normal is averaged over.
enum class NormalSharing {
    PerVertex,    // over the triangles using that vertex: split vertices keep hard edges (glTF's vertex is its unit)
    PerPosition,  // over every triangle at that position (bit-identical): a uv seam is no crease (OBJ)
};

// Sets mesh.normals (resized to the vertex count) to the angle-weighted average of the unit face
// normals around each vertex, shared as `sharing` says. A vertex with only zero-area triangles (or
// whose face normals cancel) gets the direction from the origin to it, or +z at the origin.
void computeNormals(TriangleMesh& mesh, NormalSharing sharing);

// Sets mesh.tangents from positions, normals and uvs (all of the vertex count; see the top of the file
// for the construction). A vertex whose triangles all have degenerate uvs (zero uv area) gets a unit
// vector orthogonal to its normal and w = +1.
void computeTangents(TriangleMesh& mesh);

// Makes given tangents usable: xyz orthogonalised against the normal and normalised (any orthogonal
// unit vector when that vanishes), w to ±1 by its sign.
void orthonormalizeTangents(TriangleMesh& mesh);

// Normalises mesh.normals; a zero normal (a file may hold one) becomes the computed one of that vertex.
void normalizeNormals(TriangleMesh& mesh, NormalSharing sharing);

// Sets mesh.displaceDirections: per distinct position (bit-identical, +0 and -0 alike), the normalised
// angle-weighted sum of the face normals of every triangle touching it, so every vertex at a position
// moves the same way and a uv seam or a hard edge does not crack. Where that sum vanishes (a sheet
// folded onto itself) the normalised sum of the vertex normals at the position, and where that
// vanishes too the normal of its first vertex: still one direction per position.
void computeDisplaceDirections(TriangleMesh& mesh);

// What fitToUnitSphere did: fitted = (original - center) * scale.
struct MeshFit {
    glm::dvec3 center{0.0};  // the original bounding box's centre
    double scale = 1.0;
    double radius = 0.0;     // the original distance from the centre to the farthest vertex
};

// Moves the bounding box's centre to the origin and scales uniformly so the farthest vertex is at
// distance 1 (the parametric sphere's radius, which presets' noise scales assume). Normals and tangents
// are unchanged by a uniform scale. A mesh whose vertices are all at one point is refused (Mesh).
Result<MeshFit> fitToUnitSphere(TriangleMesh& mesh);

// Checks a mesh: at least one triangle, an index count that is a multiple of 3, every index in range,
// the vertex and triangle limits (core/limits.h), uvs for every vertex, every value finite. With
// complete, also normals, tangents and displaceDirections for every vertex, unit length (1e-3),
// tangent w = ±1; without, those arrays may be empty. Errors are Mesh (Limit for the caps), in
// mesh.source, naming the vertex or triangle.
Status checkMesh(const TriangleMesh& mesh, bool complete = true);

}  // namespace relevo
