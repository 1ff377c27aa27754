// Per-pixel refinement onto the true surface (docs/ARCHITECTURE.md, "Adaptive tessellation"): the
// tessellated triangles are only a close approximation of P(u, v) = S + H·h·N between their vertices,
// so a pixel's interpolated uv is not where its view ray meets the displaced surface. Newton steps
// on P(u + a, v + b) = eye + t·dir move uv onto the true hit; each step is limited to a few pixels'
// worth of uv so it stays on the bump the triangle approximates. Every step and the final normal
// read the same frame — exact from one jet evaluation of the graph, or the thesis's forward
// differences (3 evaluations) — at one call site in one loop, so the driver compiles one copy of the
// graph for the whole refinement. Needs lib/surface.glsl, the material, lib/displaced_surface.glsl
// and the normals choice (the normals pragma) before it.
#ifndef RELEVO_LIB_TRUE_SURFACE_GLSL
#define RELEVO_LIB_TRUE_SURFACE_GLSL

uniform int u_refineSteps;  // Newton steps per pixel; 0: the interpolated uv (the thesis)
const float kRefineMinSegmentPixels = 1.5;
const int kRefineMaxSteps = 4;

// The displaced point, its derivatives and its unit normal at uv, by the program's normals choice.
void relevo_displacedFrame(vec2 uv, float epsilon, vec3 fallbackNormal, out vec3 p, out vec3 pu, out vec3 pv, out vec3 n) {
    if (RELEVO_NORMAL_SOURCE == 2) relevo_analyticFrame(uv, p, pu, pv, n);
    else relevo_differenceFrame(uv, epsilon, fallbackNormal, p, pu, pv, n);
}

// uv moved onto the ray from eyeObject towards the pixel (segmentPixels: the patch's longest triangle
// edge on screen; no steps where it is about a pixel, as every pixel is then within a pixel of its
// true hit); normalOut is the displaced surface's normal there, pointOut the displaced point (object
// space), refined whether any step was taken.
vec2 relevo_refineToTrueSurface(vec2 uv, vec3 eyeObject, vec3 pixelObject, float epsilon, vec3 fallbackNormal,
                                float segmentPixels, out vec3 normalOut, out vec3 pointOut, out bool refined) {
    vec3 dir = normalize(pixelObject - eyeObject);
    vec2 maxStep = 3.0 * max(fwidth(uv), vec2(1e-7));
    int steps = segmentPixels > kRefineMinSegmentPixels ? min(u_refineSteps, kRefineMaxSteps) : 0;
    refined = steps > 0;
    for (int k = 0; k <= kRefineMaxSteps; ++k) {
        vec3 pu, pv;
        relevo_displacedFrame(uv, epsilon, fallbackNormal, pointOut, pu, pv, normalOut);
        if (k >= steps) break;
        // Solve pu·a + pv·b − dir·t = eye − p (Cramer's rule).
        vec3 rhs = eyeObject - pointOut;
        float det = dot(pu, cross(pv, -dir));
        if (abs(det) < 1e-12) break;
        vec2 step = vec2(dot(rhs, cross(pv, -dir)), dot(pu, cross(rhs, -dir))) / det;
        uv += clamp(step, -maxStep, maxStep);
    }
    return uv;
}

#endif  // RELEVO_LIB_TRUE_SURFACE_GLSL
