#version 450 core
// Bakes the material over the surface's uv domain: R = displacement h, GBA = the displaced surface's
// tangent-space normal (T = Su/|Su|, B = N × T), from central differences half a texel wide.
#pragma relevo include "lib/surface.glsl"
#pragma relevo material
#pragma relevo include "lib/displaced_surface.glsl"

out vec4 bakedHeightNormal;
uniform vec2 u_bakeSize;  // target size in texels

void main() {
    vec2 uv = gl_FragCoord.xy / u_bakeSize;  // texel centres, as GL samples them
    vec3 position, du, dv, normal;
    relevo_surface(uv, position, du, dv, normal);
    float h = relevo_displacement(position, uv, normal);
    vec2 e = 0.5 / u_bakeSize;
    vec3 pu = relevo_displacedPoint(uv + vec2(e.x, 0.0)) - relevo_displacedPoint(uv - vec2(e.x, 0.0));
    vec3 pv = relevo_displacedPoint(uv + vec2(0.0, e.y)) - relevo_displacedPoint(uv - vec2(0.0, e.y));
    vec3 c = cross(pu, pv);
    vec3 n = length(c) > 1e-20 ? normalize(c) : normal;
    vec3 t = normalize(du - dot(du, normal) * normal);
    vec3 b = cross(normal, t);
    bakedHeightNormal = vec4(h, dot(n, t), dot(n, b), dot(n, normal));
}
