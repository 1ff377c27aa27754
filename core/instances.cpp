// The instance grid, the C++ twin of shaders/lib/instances.glsl.
#include "core/instances.h"

#include <algorithm>
#include <cmath>

namespace relevo {

int instanceGridSide(int instances) {
    return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max(instances, 1)))));
}

std::array<double, 3> instanceOffset(int instance, int instances, double spacing) {
    const int k = instanceGridSide(instances);
    const double half = 0.5 * double(k - 1);
    return {(double(instance % k) - half) * spacing, (double(instance / k) - half) * spacing, 0.0};
}

}  // namespace relevo
