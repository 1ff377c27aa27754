#version 450 core
// The tessellated variant: maps (u, v) onto the surface and displaces along the normal by the graph.
#pragma relevo spacing
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/instances.glsl"
#pragma relevo include "lib/patch_grid.glsl"
#pragma relevo material
#pragma relevo include "lib/displaced_surface.glsl"

patch in vec4 tcUvRect;  // the patch's uv corners (surface.tesc)
patch in int tcInstance;
patch in float tcSegmentPixels;
out vec2 teUv;
out vec3 tePosWorld;
flat out int teInstance;
flat out float teSegmentPixels;

void main() {
    vec2 uv = relevo_patchUv(tcUvRect, gl_TessCoord.xy);
    vec3 position, du, dv, normal;
    relevo_surface(relevo_surfaceWrap(uv), position, du, dv, normal);
    float h = relevo_displacement(position, uv, normal);
    vec3 displaced = position + u_heightScale * h * normal;
    vec3 world = (u_model * vec4(displaced, 1.0)).xyz + relevo_instanceOffset(tcInstance);
    teUv = uv;
    tePosWorld = world;
    teInstance = tcInstance;
    teSegmentPixels = tcSegmentPixels;
    gl_Position = u_viewProjection * vec4(world, 1.0);
}
