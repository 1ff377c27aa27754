#version 450 core
// The tessellated variant's pixels: per-pixel normals of the displaced surface, Phong lighting,
// base colour from the graph.
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/lighting.glsl"
#pragma relevo material
#pragma relevo include "lib/displaced_surface.glsl"
#pragma relevo include "lib/instances.glsl"
#pragma relevo include "lib/true_surface.glsl"

in vec2 teUv;
in vec3 tePosWorld;
flat in int teInstance;
flat in float teSegmentPixels;
out vec4 fragColor;

uniform int u_normalSource;      // 0: finite differences of the graph (the thesis), 1: tangent-space normal map
uniform float u_normalEpsilon;   // the thesis uses 1e-4
uniform sampler2D u_normalMap;   // RGB: tangent-space normal · ½ + ½
uniform int u_shading;           // 0: lit, 1: object-space normal as colour

void main() {
    vec2 uv = teUv;
    vec3 world = tePosWorld;
    vec3 position, du, dv, normal;
    relevo_surface(uv, position, du, dv, normal);
    vec3 normalObject;
    if (u_normalSource == 0 && u_refineSteps > 0) {
        vec3 offset = relevo_instanceOffset(teInstance);
        vec3 eyeObject = (u_modelInverse * vec4(u_cameraWorld - offset, 1.0)).xyz;
        vec3 pixelObject = (u_modelInverse * vec4(tePosWorld - offset, 1.0)).xyz;
        vec3 hit;
        uv = relevo_refineToTrueSurface(uv, eyeObject, pixelObject, u_normalEpsilon, normal, teSegmentPixels, normalObject, hit);
        relevo_surface(uv, position, du, dv, normal);
        world = (u_model * vec4(hit, 1.0)).xyz + offset;
    } else {
        normalObject = u_normalSource == 1
            ? relevo_tangentToObject(texture(u_normalMap, uv).xyz * 2.0 - 1.0, du, normal)
            : relevo_differenceNormal(uv, u_normalEpsilon, normal);
    }
    if (u_shading == 1) {
        fragColor = vec4(normalObject * 0.5 + 0.5, 1.0);
        return;
    }
    vec3 base = relevo_baseColor(position, uv, normal);
    fragColor = vec4(relevo_phong(u_normalMatrix * normalObject, world, base, 1.0), 1.0);
}
