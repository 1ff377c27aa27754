// How many patches a surface is drawn with (docs/ARCHITECTURE.md, "Adaptive tessellation"). A patch
// holds at most 64 segments per side (GL_MAX_TESS_GEN_LEVEL), so the grid bounds the finest density;
// but every patch costs vertex and control work even when it is a pixel wide, so a draw uses no more
// patches than its largest instance on screen needs to reach the pixel target.
#pragma once
#include <array>
#include <glm/glm.hpp>

#include "core/render_settings.h"

namespace relevo {

// The grid a surface gets in adaptive mode when the material names none: each patch near square, and
// the finest level reaching about 1 pixel per edge when the surface fills an 800×600 view.
std::array<int, 2> defaultPatchGrid(SurfaceKind surface);

// The coarsest grid that still has the surface's shape: corner points that span a solid (a sphere
// of 2 × 4 patches is an octahedron; of 1 × 1, four coincident points).
std::array<int, 2> minimumPatchGrid(SurfaceKind surface);

// The grid the settings ask for: settings.patches, or when that is {0, 0} the default grid in
// adaptive mode and one patch in uniform mode (the thesis's).
std::array<int, 2> requestedPatchGrid(const RenderSettings& settings);

// What one draw needs to know of its view to size the grid.
struct DrawView {
    glm::vec3 eye{0.0f};
    double pixelsPerUnitAtUnitDepth = 0.0;  // viewport height / 2 · projection[1][1]
    int maxTessLevel = 64;
};

// The grid a draw uses: in uniform mode the requested one; in adaptive mode the requested one
// coarsened to what the instance nearest to the eye needs for the pixel target (twice that, for
// perspective within the instance and relief seen from the side), never below minimumPatchGrid.
std::array<int, 2> drawPatchGrid(const RenderSettings& settings, const DrawView& view);

}  // namespace relevo
