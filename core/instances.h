// Instance layout of many copies of one surface (benchmark Table 2, shaders/lib/instances.glsl): instance
// i of N sits on a k×k grid, k = ceil(sqrt(N)), in the world xy-plane, centred on the origin, spacing
// apart, at cell (i mod k, i div k). Instance 0 of 1 is at the origin.
#pragma once
#include <array>

namespace relevo {

int instanceGridSide(int instances);
std::array<double, 3> instanceOffset(int instance, int instances, double spacing);

}  // namespace relevo
