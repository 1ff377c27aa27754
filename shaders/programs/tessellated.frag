#version 450 core
// The tessellated variant's pixels: per-pixel normals of the displaced surface, Phong lighting,
// base colour from the graph.
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/lighting.glsl"
#pragma relevo normals
#pragma relevo material
#pragma relevo include "lib/displaced_surface.glsl"
#pragma relevo include "lib/instances.glsl"
#pragma relevo include "lib/true_surface.glsl"

in vec2 teUv;
in vec3 tePosWorld;
flat in int teInstance;
flat in float teSegmentPixels;
out vec4 fragColor;

uniform float u_normalEpsilon;   // the thesis uses 1e-4
uniform sampler2D u_normalMap;   // RGB: tangent-space normal · ½ + ½
uniform int u_shading;           // 0: lit, 1: object-space normal as colour, 2: the shaded point's uv

void main() {
    vec2 uv = teUv;
    vec3 world = tePosWorld;
    vec3 position, du, dv, normal;
    relevo_surface(uv, position, du, dv, normal);
    vec3 normalObject;
    if (RELEVO_NORMAL_SOURCE == 1) {
        normalObject = relevo_tangentToObject(texture(u_normalMap, uv).xyz * 2.0 - 1.0, du, normal);
    } else {
        // The normal at the pixel's point of the true surface, after the Newton steps (none in the
        // thesis's mode, which shades the interpolated uv).
        vec3 offset = relevo_instanceOffset(teInstance);
        vec3 eyeObject = (u_modelInverse * vec4(u_cameraWorld - offset, 1.0)).xyz;
        vec3 pixelObject = (u_modelInverse * vec4(tePosWorld - offset, 1.0)).xyz;
        vec3 hit;
        bool refined;
        uv = relevo_refineToTrueSurface(uv, eyeObject, pixelObject, u_normalEpsilon, normal, teSegmentPixels, normalObject,
                                        hit, refined);
        if (refined) {
            relevo_surface(uv, position, du, dv, normal);
            world = (u_model * vec4(hit, 1.0)).xyz + offset;
        }
    }
    if (u_shading == 2) {
        fragColor = vec4(uv, 0.0, 1.0);
        return;
    }
    if (u_shading == 1) {
        fragColor = vec4(normalObject * 0.5 + 0.5, 1.0);
        return;
    }
    vec3 base = relevo_baseColor(position, uv, normal);
    fragColor = vec4(relevo_phong(u_normalMatrix * normalObject, world, base, 1.0), 1.0);
}
