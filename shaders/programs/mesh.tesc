#version 450 core
// Tessellation levels of one mesh triangle. Uniform mode (the thesis's): u_tessInner and
// u_tessOuter. Adaptive mode: each outer level from its edge's projected size on the displaced
// shell (lib/adaptive_levels.glsl), computed from the edge's two end points alone, so the two
// triangles that share an edge give it the same level and no crack opens; the inner level is the
// largest outer one; triangles wholly outside the frustum get level 0. No back-face culling: a
// mesh may be open, so a triangle facing away may still be seen through a hole.
layout(vertices = 3) out;
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/adaptive_levels.glsl"

in vec3 vPosition[];
in vec3 vNormal[];
in vec2 vUv[];
in vec4 vTangent[];
in vec3 vDirection[];
in vec3 vShellMid[];
in vec3 vShellHalf[];
out vec3 tcPosition[];
out vec3 tcNormal[];
out vec2 tcUv[];
out vec4 tcTangent[];
out vec3 tcDirection[];
patch out vec3 tcPu;  // ∂P/∂u and ∂P/∂v of the flat triangle (zero where its uvs are degenerate)
patch out vec3 tcPv;

uniform int u_tessMode;  // 0: uniform (the thesis), 1: adaptive
uniform float u_tessInner;
uniform float u_tessOuter;
uniform float u_maxTessLevel;  // GL_MAX_TESS_GEN_LEVEL

bool relevo_triangleCulled() {
    if (u_cullPatches == 0) return false;
    vec3 p0 = (u_model * vec4(vPosition[0], 1.0)).xyz, p1 = (u_model * vec4(vPosition[1], 1.0)).xyz,
         p2 = (u_model * vec4(vPosition[2], 1.0)).xyz;
    vec3 centre = (p0 + p1 + p2) / 3.0;
    float reach = max(max(distance(centre, p0), distance(centre, p1)), distance(centre, p2));
    float maxDisplacement = u_heightScale * max(abs(u_heightBounds.x), abs(u_heightBounds.y)) * length(mat3(u_model)[0]);
    return relevo_sphereOutsideFrustum(centre, reach + maxDisplacement);
}

void main() {
    tcPosition[gl_InvocationID] = vPosition[gl_InvocationID];
    tcNormal[gl_InvocationID] = vNormal[gl_InvocationID];
    tcUv[gl_InvocationID] = vUv[gl_InvocationID];
    tcTangent[gl_InvocationID] = vTangent[gl_InvocationID];
    tcDirection[gl_InvocationID] = vDirection[gl_InvocationID];
    if (gl_InvocationID == 0) {
        // P(u, v) on the triangle: e1 = Pu Δu1 + Pv Δv1, e2 = Pu Δu2 + Pv Δv2.
        vec3 e1 = vPosition[1] - vPosition[0], e2 = vPosition[2] - vPosition[0];
        vec2 d1 = vUv[1] - vUv[0], d2 = vUv[2] - vUv[0];
        float det = d1.x * d2.y - d2.x * d1.y;
        bool mapped = abs(det) > 1e-20;
        tcPu = mapped ? (e1 * d2.y - e2 * d1.y) / det : vec3(0.0);
        tcPv = mapped ? (e2 * d1.x - e1 * d2.x) / det : vec3(0.0);
        if (u_tessMode == 0) {
            float inner = clamp(u_tessInner, 1.0, u_maxTessLevel);
            float outer = clamp(u_tessOuter, 1.0, u_maxTessLevel);
            gl_TessLevelInner[0] = inner;
            gl_TessLevelOuter[0] = outer;
            gl_TessLevelOuter[1] = outer;
            gl_TessLevelOuter[2] = outer;
        } else if (relevo_triangleCulled()) {
            gl_TessLevelOuter[0] = 0.0;
            gl_TessLevelOuter[1] = 0.0;
            gl_TessLevelOuter[2] = 0.0;
            gl_TessLevelInner[0] = 0.0;
        } else {
            // Outer edge k is the one opposite corner k (where gl_TessCoord[k] = 0).
            vec2 e0 = relevo_edgeLevel(vShellMid[1], vShellHalf[1], vShellMid[2], vShellHalf[2], u_maxTessLevel);
            vec2 e1l = relevo_edgeLevel(vShellMid[2], vShellHalf[2], vShellMid[0], vShellHalf[0], u_maxTessLevel);
            vec2 e2l = relevo_edgeLevel(vShellMid[0], vShellHalf[0], vShellMid[1], vShellHalf[1], u_maxTessLevel);
            gl_TessLevelOuter[0] = e0.x;
            gl_TessLevelOuter[1] = e1l.x;
            gl_TessLevelOuter[2] = e2l.x;
            gl_TessLevelInner[0] = max(max(e0.x, e1l.x), e2l.x);
        }
    }
}
