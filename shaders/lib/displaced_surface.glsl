// The displaced surface P(u, v) = S(u, v) + H · h(u, v) · N(u, v), for normals by differences and POM hits.
// Needs lib/surface.glsl and the material (relevo_displacement) before it.
uniform float u_heightScale;  // H: the material's height scale

vec3 relevo_displacedPoint(vec2 uv) {
    vec3 position, du, dv, normal;
    relevo_surface(uv, position, du, dv, normal);
    return position + u_heightScale * relevo_displacement(position, uv, normal) * normal;
}

// The thesis's per-pixel normal: three evaluations, forward differences of step epsilon in (u, v).
// Falls back to the undisplaced normal where the surface is degenerate (the sphere's poles).
vec3 relevo_differenceNormal(vec2 uv, float epsilon, vec3 fallbackNormal) {
    vec3 p0 = relevo_displacedPoint(uv);
    vec3 p1 = relevo_displacedPoint(uv + vec2(epsilon, 0.0));
    vec3 p2 = relevo_displacedPoint(uv + vec2(0.0, epsilon));
    vec3 c = cross(p1 - p0, p2 - p0);
    float len = length(c);
    return len > 1e-20 ? c / len : fallbackNormal;
}

// A tangent-space normal (from a normal map, components in [-1, 1]) to object space, with the
// orthonormal frame T = Su/|Su|, B = N × T.
vec3 relevo_tangentToObject(vec3 tangentNormal, vec3 du, vec3 normal) {
    vec3 t = normalize(du - dot(du, normal) * normal);
    vec3 b = cross(normal, t);
    return normalize(tangentNormal.x * t + tangentNormal.y * b + tangentNormal.z * normal);
}
