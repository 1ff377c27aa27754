// Orbit camera matrices.
#include "app/render/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace relevo {

glm::vec3 OrbitCamera::eye() const {
    const double az = glm::radians(azimuthDegrees), el = glm::radians(elevationDegrees);
    return target + glm::vec3(static_cast<float>(distance * std::cos(el) * std::cos(az)),
                     static_cast<float>(distance * std::cos(el) * std::sin(az)),
                     static_cast<float>(distance * std::sin(el)));
}

glm::mat4 OrbitCamera::view() const {
    // Looking straight down, +z cannot be the up vector; +y serves there.
    const bool overhead = std::abs(elevationDegrees) > 89.9;
    return glm::lookAt(eye(), target, overhead ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1));
}

glm::mat4 OrbitCamera::projection(double aspect) const {
    const float nearPlane = static_cast<float>(std::max(distance * 0.01, 1e-3));
    const float farPlane = static_cast<float>(distance * 10.0 + 10.0);
    return glm::perspective(static_cast<float>(glm::radians(fovYDegrees)), static_cast<float>(aspect), nearPlane, farPlane);
}

double framingDistance(double radius, double fovYDegrees, double fraction) {
    const double halfAngle = glm::radians(fovYDegrees) * 0.5;
    return radius / (std::tan(halfAngle) * fraction);
}

}  // namespace relevo
