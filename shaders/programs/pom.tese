#version 450 core
// The POM variant's geometry: the undisplaced surface lifted to the top of the relief's guaranteed
// bounds, S + H·hi·N, so the march runs inward through the volume the tessellated variant fills.
#pragma relevo spacing
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/instances.glsl"
#pragma relevo include "lib/patch_grid.glsl"

patch in vec4 tcUvRect;  // the patch's uv corners (surface.tesc)
patch in int tcInstance;
out vec2 teUv;
out vec3 tePosWorld;
flat out int teInstance;

uniform float u_heightScale;
uniform vec2 u_shellRange;  // guaranteed bounds of the displacement over the surface

void main() {
    vec2 uv = relevo_patchUv(tcUvRect, gl_TessCoord.xy);
    vec3 position, du, dv, normal;
    relevo_surface(relevo_surfaceWrap(uv), position, du, dv, normal);
    vec3 top = position + u_heightScale * u_shellRange.y * normal;
    vec3 world = (u_model * vec4(top, 1.0)).xyz + relevo_instanceOffset(tcInstance);
    teUv = uv;
    tePosWorld = world;
    teInstance = tcInstance;
    gl_Position = u_viewProjection * vec4(world, 1.0);
}
