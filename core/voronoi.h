// Worley (Voronoi) noise in the style of Blender's Voronoi texture: feature points jittered inside
// the integer cells (one per cell, from Perlin's permutation, core/lattice_hash.h, so the GLSL twin
// shaders/lib/voronoi.glsl picks the same points), searched over the 27 (3D) or 9 (2D) cells around
// the sample's cell.
#pragma once
#include <array>

namespace relevo {

enum class VoronoiFeature { F1 = 0, F2 = 1, F2MinusF1 = 2, CellId = 3, DistanceToEdge = 4 };
enum class VoronoiMetric { Euclidean = 0, Manhattan = 1, Chebyshev = 2 };

struct VoronoiSample {
    double distance = 0.0;                   // the chosen feature (cell_id: the cell's random value in [0, 1))
    std::array<double, 3> gradient{0, 0, 0}; // ∂distance/∂p (in the noise's own, scaled, coordinates)
    std::array<double, 3> color{0, 0, 0};    // the nearest point's cell's random colour, each in [0, 1]
};

// The feature point of a cell is cell + jitter · r with h the cell's hash P[P[P[x] + y] + z] (2D:
// P[P[x] + y]) from Perlin's table and r the bits 0–9, 10–19, 20–29 of lattice::mix32(h), each / 1023
// (2D: two components); cell_id is h / 256 and the colour the low three bytes of mix32(h + 256) / 255. Ties between equally near points go to the first cell in
// the search order (x fastest, then y, then z, offsets −1, 0, 1). distance_to_edge is Inigo Quilez's
// two-pass distance to the nearest bisector of the nearest point and another, Euclidean whatever the
// metric.
VoronoiSample voronoi3(double x, double y, double z, double jitter, VoronoiFeature feature, VoronoiMetric metric);
VoronoiSample voronoi2(double x, double y, double jitter, VoronoiFeature feature, VoronoiMetric metric);

// Bounds for jitter in [0, 1]: F1 ≤ the farthest point of the sample's own cell, F2 ≤ the farther of
// the own cell's and a neighbour's point; distance_to_edge ≤ (F1 + F2) / 2 in the Euclidean metric.
// dimension 2 or 3; feature and metric as above.
double voronoiUpperBound(int dimension, VoronoiFeature feature, VoronoiMetric metric);
// Lipschitz constant of the distance (per unit of the noise's coordinates); inf for cell_id.
double voronoiLipschitz(int dimension, VoronoiFeature feature, VoronoiMetric metric);

}  // namespace relevo
