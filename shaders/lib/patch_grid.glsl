// The surface as a grid of u_patchCount.x × u_patchCount.y quad patches per instance, drawn without
// vertex buffers: vertex k of the draw is corner k % 4 of patch k / 4 (row-major in u, then v).
// Corner uvs come from integer indices, so the corner two patches share is the same float in both,
// and the TES interpolates as (1 − t) a + t b, which is exactly a at t = 0 and b at t = 1: together
// with relevo_surfaceWrap this makes shared edges bit-identical (docs/ARCHITECTURE.md, "Adaptive tessellation").
#ifndef RELEVO_LIB_PATCH_GRID_GLSL
#define RELEVO_LIB_PATCH_GRID_GLSL

uniform ivec2 u_patchCount;

// Corners in the order of the quad domain: (0,0), (1,0), (1,1), (0,1).
vec2 relevo_patchCornerUv(int vertexId) {
    int patchIndex = vertexId / 4, corner = vertexId % 4;
    ivec2 cell = ivec2(patchIndex % u_patchCount.x, patchIndex / u_patchCount.x);
    ivec2 offset = ivec2(corner == 1 || corner == 2 ? 1 : 0, corner >= 2 ? 1 : 0);
    return vec2(cell + offset) / vec2(u_patchCount);
}

// uv of a tessellation coordinate inside the patch whose corners are rect.xy (t = 0) and rect.zw (t = 1).
vec2 relevo_patchUv(vec4 rect, vec2 t) {
    precise vec2 uv = (1.0 - t) * rect.xy + t * rect.zw;
    return uv;
}

#endif  // RELEVO_LIB_PATCH_GRID_GLSL
