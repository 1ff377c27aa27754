#version 450 core
// One corner of one patch of the surface's patch grid (lib/patch_grid.glsl) per vertex, drawn
// without vertex buffers. It evaluates the undisplaced surface at the corner and lifts it to both
// ends of the displacement's guaranteed bounds, so the TCS can size and cull edges on the displaced
// shell (lib/adaptive_levels.glsl). A frame of many instances may be split into several draws (see
// RenderSettings::instancesPerDraw); u_instanceBase is the first instance of this one.
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/instances.glsl"
#pragma relevo include "lib/patch_grid.glsl"

uniform int u_instanceBase;
uniform float u_heightScale;
uniform vec2 u_heightBounds;  // guaranteed [lo, hi] of h over the surface (docs/MATH.md, "Interval analysis of a graph")

out vec2 vUv;
out vec3 vShellMid;   // world position of the corner displaced by H · (lo + hi) / 2
out vec3 vShellHalf;  // world vector from there to H · hi
flat out int vInstance;

void main() {
    vInstance = gl_InstanceID + u_instanceBase;
    vUv = relevo_patchCornerUv(gl_VertexID);
    vec3 position, du, dv, normal;
    relevo_surface(relevo_surfaceWrap(vUv), position, du, dv, normal);
    vec3 offset = relevo_instanceOffset(vInstance);
    float mid = 0.5 * (u_heightBounds.x + u_heightBounds.y), halfThickness = 0.5 * (u_heightBounds.y - u_heightBounds.x);
    vShellMid = (u_model * vec4(position + u_heightScale * mid * normal, 1.0)).xyz + offset;
    vShellHalf = mat3(u_model) * (u_heightScale * halfThickness * normal);
}
