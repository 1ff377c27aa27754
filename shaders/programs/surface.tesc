#version 450 core
// Tessellation levels of one patch of the surface's patch grid. Uniform mode (the thesis's): the
// levels are u_tessInner and u_tessOuter. Adaptive mode: each outer level from its edge's projected
// size on the displaced shell, inner levels the largest of the opposite outer ones, and patches that
// are outside the frustum or face away get level 0 (lib/adaptive_levels.glsl). Levels are clamped
// to what the GPU allows.
layout(vertices = 4) out;
#pragma relevo include "lib/surface.glsl"
#pragma relevo include "lib/transform.glsl"
#pragma relevo include "lib/instances.glsl"
#pragma relevo include "lib/adaptive_levels.glsl"

in vec2 vUv[];
in vec3 vShellMid[];
in vec3 vShellHalf[];
flat in int vInstance[];
patch out vec4 tcUvRect;  // the patch's uv corners: (u0, v0, u1, v1)
patch out int tcInstance;
patch out float tcSegmentPixels;  // the longest triangle edge on screen, about (lib/true_surface.glsl)

uniform int u_tessMode;  // 0: uniform (the thesis), 1: adaptive
uniform float u_tessInner;
uniform float u_tessOuter;
uniform float u_maxTessLevel;  // GL_MAX_TESS_GEN_LEVEL

bool relevo_culled() {
    if (u_cullPatches == 0) return false;
    vec2 centreUv = 0.5 * (vUv[0] + vUv[2]);
    vec3 position, du, dv, normal;
    relevo_surface(relevo_surfaceWrap(centreUv), position, du, dv, normal);
    vec3 offset = relevo_instanceOffset(vInstance[0]);
    vec3 centre = (u_model * vec4(position, 1.0)).xyz + offset;
    vec3 normalWorld = normalize(u_normalMatrix * normal);
    // Every point of the patch is within half its arc in u plus half in v of the centre point.
    float patchArc = 0.5 * dot(relevo_surfaceMaxSpeed(), abs(vUv[2] - vUv[0]));
    float maxDisplacement = u_heightScale * max(abs(u_heightBounds.x), abs(u_heightBounds.y));
    float radius = patchArc + maxDisplacement;
    if (relevo_sphereOutsideFrustum(centre, radius)) return true;
    vec3 eyeObject = (u_modelInverse * vec4(u_cameraWorld - offset, 1.0)).xyz;
    return relevo_patchFacesAway(centre, normalWorld, radius, patchArc, maxDisplacement, eyeObject);
}

void main() {
    if (gl_InvocationID == 0) {
        tcUvRect = vec4(vUv[0], vUv[2]);
        tcInstance = vInstance[0];
        tcSegmentPixels = 1e30;  // unknown in uniform mode
        if (u_tessMode == 0) {
            float inner = clamp(u_tessInner, 1.0, u_maxTessLevel);
            float outer = clamp(u_tessOuter, 1.0, u_maxTessLevel);
            gl_TessLevelInner[0] = inner;
            gl_TessLevelInner[1] = inner;
            gl_TessLevelOuter[0] = outer;
            gl_TessLevelOuter[1] = outer;
            gl_TessLevelOuter[2] = outer;
            gl_TessLevelOuter[3] = outer;
        } else if (relevo_culled()) {
            gl_TessLevelOuter[0] = 0.0;
            gl_TessLevelOuter[1] = 0.0;
            gl_TessLevelOuter[2] = 0.0;
            gl_TessLevelOuter[3] = 0.0;
            gl_TessLevelInner[0] = 0.0;
            gl_TessLevelInner[1] = 0.0;
        } else {
            // Outer edges of the quad domain: 0 is u = 0, 1 is v = 0, 2 is u = 1, 3 is v = 1.
            vec2 e0 = relevo_edgeLevel(vShellMid[0], vShellHalf[0], vShellMid[3], vShellHalf[3], u_maxTessLevel);
            vec2 e1 = relevo_edgeLevel(vShellMid[0], vShellHalf[0], vShellMid[1], vShellHalf[1], u_maxTessLevel);
            vec2 e2 = relevo_edgeLevel(vShellMid[1], vShellHalf[1], vShellMid[2], vShellHalf[2], u_maxTessLevel);
            vec2 e3 = relevo_edgeLevel(vShellMid[3], vShellHalf[3], vShellMid[2], vShellHalf[2], u_maxTessLevel);
            gl_TessLevelOuter[0] = e0.x;
            gl_TessLevelOuter[1] = e1.x;
            gl_TessLevelOuter[2] = e2.x;
            gl_TessLevelOuter[3] = e3.x;
            gl_TessLevelInner[0] = max(e1.x, e3.x);
            gl_TessLevelInner[1] = max(e0.x, e2.x);
            tcSegmentPixels = max(max(e0.y / e0.x, e1.y / e1.x), max(e2.y / e2.x, e3.y / e3.x));
        }
    }
}
