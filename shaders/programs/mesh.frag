#version 450 core
// A displaced mesh's pixels: the displaced surface's normal at the pixel's interpolated point
// (lib/mesh_frame.glsl), Phong lighting, base colour from the graph.
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/lighting.glsl"
#pragma relevo normals
#pragma relevo material
#pragma relevo include "lib/mesh_frame.glsl"

in vec3 tePosObject;
in vec3 teNormal;
in vec2 teUv;
in vec4 teTangent;
in vec3 teDirection;
in vec3 tePosWorld;
flat in vec3 tePu;
flat in vec3 tePv;
out vec4 fragColor;

uniform float u_normalEpsilon;  // forward differences' step, object units
uniform int u_shading;          // 0: lit, 1: object-space normal as colour, 2: the shaded point's uv

void main() {
    vec3 n, t, b;
    relevo_meshTangentFrame(teNormal, teTangent, n, t, b);
    vec3 direction = normalize(teDirection);
    vec3 normalObject;
    relevo_meshDisplacedNormal(tePosObject, teUv, direction, n, t, b, tePu, tePv, u_normalEpsilon, normalObject);
    if (u_shading == 2) {
        fragColor = vec4(teUv, 0.0, 1.0);
        return;
    }
    if (u_shading == 1) {
        fragColor = vec4(normalObject * 0.5 + 0.5, 1.0);
        return;
    }
    vec3 base = relevo_baseColor(tePosObject, teUv, direction);
    fragColor = vec4(relevo_phong(u_normalMatrix * normalObject, tePosWorld, base, 1.0), 1.0);
}
