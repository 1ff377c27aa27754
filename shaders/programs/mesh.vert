#version 450 core
// One vertex of a user's triangle mesh (core/mesh.h; the attribute locations are
// relevo::MeshAttribute's). It lifts the vertex to both ends of the displacement's guaranteed
// bounds along its displacement direction, so the TCS can size and cull edges on the displaced shell
// (lib/adaptive_levels.glsl), as programs/surface.vert does for the parametric surfaces.
#pragma relevo include "lib/transform.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;             // xyz, and w = ±1: the bitangent is w · cross(normal, xyz)
layout(location = 4) in vec3 a_displaceDirection;   // shared by every vertex at this position

uniform float u_heightScale;
uniform vec2 u_heightBounds;  // guaranteed [lo, hi] of h over the mesh

out vec3 vPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;
out vec3 vDirection;
out vec3 vShellMid;   // world position of the vertex displaced by H · (lo + hi) / 2
out vec3 vShellHalf;  // world vector from there to H · hi

void main() {
    vPosition = a_position;
    vNormal = a_normal;
    vUv = a_uv;
    vTangent = a_tangent;
    vDirection = a_displaceDirection;
    float mid = 0.5 * (u_heightBounds.x + u_heightBounds.y), halfThickness = 0.5 * (u_heightBounds.y - u_heightBounds.x);
    vShellMid = (u_model * vec4(a_position + u_heightScale * mid * a_displaceDirection, 1.0)).xyz;
    vShellHalf = mat3(u_model) * (u_heightScale * halfThickness * a_displaceDirection);
}
