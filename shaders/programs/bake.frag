#version 450 core
// Bakes the material over the surface's uv domain: R = displacement h, GBA = the displaced surface's
// tangent-space normal (T = Su/|Su|, B = N × T): exact, from the graph's jet, or with the thesis's
// normals (differences) from central differences half a texel wide — or, heights alone
// (bake/heights.glsl), the undisplaced normal (0, 0, 1).
#pragma relevo include "lib/surface.glsl"
#pragma relevo normals
#pragma relevo bake_normals
#pragma relevo material
#pragma relevo include "lib/displaced_surface.glsl"

out vec4 bakedHeightNormal;
uniform vec2 u_bakeSize;  // target size in texels

void main() {
    vec2 uv = gl_FragCoord.xy / u_bakeSize;  // texel centres, as GL samples them
    vec3 position, du, dv, normal;
    relevo_surface(uv, position, du, dv, normal);
    float h;
    vec3 n;
    if (!RELEVO_BAKE_NORMALS) {
        h = relevo_displacement(position, uv, normal);
        n = normal;
    } else if (RELEVO_NORMAL_SOURCE != 0) {
        vec3 point, pu, pv;  // h and the normal from one jet evaluation
        h = relevo_analyticFrame(uv, point, pu, pv, n);
    } else {
        h = relevo_displacement(position, uv, normal);
        // ±half a texel in u, then in v: one call site of the graph for the four points.
        vec2 e = 0.5 / u_bakeSize;
        vec3 p[4];
        for (int k = 0; k < 4; ++k) {
            vec2 offset = k < 2 ? vec2(k == 0 ? e.x : -e.x, 0.0) : vec2(0.0, k == 2 ? e.y : -e.y);
            p[k] = relevo_displacedPoint(uv + offset);
        }
        vec3 c = cross(p[0] - p[1], p[2] - p[3]);
        n = length(c) > 1e-20 ? normalize(c) : normal;
    }
    vec3 t = normalize(du - dot(du, normal) * normal);
    vec3 b = cross(normal, t);
    bakedHeightNormal = vec4(h, dot(n, t), dot(n, b), dot(n, normal));
}
