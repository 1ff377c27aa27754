// The patch grid of a draw.
#include "core/patch_grid.h"

#include <algorithm>
#include <cmath>

#include "core/instances.h"
#include "core/surface.h"

namespace relevo {

std::array<int, 2> defaultPatchGrid(SurfaceKind surface) {
    switch (surface) {
        case SurfaceKind::Sphere: return {16, 32};    // u spans π r, v 2π r
        case SurfaceKind::Cylinder: return {32, 8};   // u spans 2π r, v the height 2 r
        case SurfaceKind::Torus: return {32, 12};     // u the centre circle, v the tube
        case SurfaceKind::Plane: return {16, 16};
    }
    return {16, 16};
}

std::array<int, 2> minimumPatchGrid(SurfaceKind surface) {
    switch (surface) {
        case SurfaceKind::Sphere: return {2, 4};
        case SurfaceKind::Cylinder: return {4, 1};
        case SurfaceKind::Torus: return {4, 3};
        case SurfaceKind::Plane: return {1, 1};
    }
    return {1, 1};
}

std::array<int, 2> requestedPatchGrid(const RenderSettings& s) {
    if (s.patches[0] > 0 && s.patches[1] > 0) return s.patches;
    return s.tessMode == TessMode::Adaptive ? defaultPatchGrid(s.surface) : std::array<int, 2>{1, 1};
}

std::array<int, 2> drawPatchGrid(const RenderSettings& s, const DrawView& view) {
    const std::array<int, 2> grid = requestedPatchGrid(s);
    if (s.tessMode != TessMode::Adaptive || view.pixelsPerUnitAtUnitDepth <= 0) return grid;
    // The surface with its relief lies within this radius of its instance's centre.
    const double relief = s.heightScale * std::max(std::abs(s.heightBounds[0]), std::abs(s.heightBounds[1]));
    const double radius = surfaceMaxExtent(s.surface, s.shape) + (std::isfinite(relief) ? relief : 0.0);
    const int instances = std::max(s.instanceCount, 1);
    double nearest = INFINITY;
    for (int i = 0; i < instances; ++i) {
        const std::array<double, 3> o = instanceOffset(i, instances, s.instanceSpacing);
        const double dx = o[0] - view.eye.x, dy = o[1] - view.eye.y, dz = o[2] - view.eye.z;
        nearest = std::min(nearest, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    const double depth = nearest - radius;
    if (!(depth > 1e-6) || !std::isfinite(relief)) return grid;  // the eye is in or at the relief: the full grid
    const double pixelsPerUnit = view.pixelsPerUnitAtUnitDepth / depth;
    // The longest u and v lines of the surface, in object units (the metric's largest values).
    const std::array<double, 2> length = surfaceMaxMetric(s.surface, s.shape);
    const std::array<int, 2> least = minimumPatchGrid(s.surface);
    std::array<int, 2> out{};
    for (int axis = 0; axis < 2; ++axis) {
        const double segments = length[axis] * pixelsPerUnit / std::max(s.pixelsPerEdge, 1e-3);
        const double needed = std::max(std::ceil(2.0 * segments / std::max(view.maxTessLevel, 1)), double(least[axis]));
        out[axis] = static_cast<int>(std::min(needed, double(grid[axis])));
    }
    return out;
}

}  // namespace relevo
