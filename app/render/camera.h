// An orbit camera around the origin (z up, as the thesis's surfaces), and its matrices.
#pragma once
#include <glm/glm.hpp>

namespace relevo {

struct OrbitCamera {
    double azimuthDegrees = 30.0;    // around +z, from +x
    double elevationDegrees = 25.0;  // above the xy-plane
    double distance = 4.0;
    double fovYDegrees = 40.0;
    glm::vec3 target{0.0f};  // the point orbited (the editor pans it; everything else keeps the origin)

    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(double aspect) const;
    glm::mat4 viewProjection(double aspect) const { return projection(aspect) * view(); }

    bool operator==(const OrbitCamera&) const = default;
};

// The distance at which a sphere of the given radius fills the given fraction of the view's height.
double framingDistance(double radius, double fovYDegrees, double fraction);

}  // namespace relevo
