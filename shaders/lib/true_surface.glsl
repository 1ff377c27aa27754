// Per-pixel refinement onto the true surface (docs/ARCHITECTURE.md, "Adaptive tessellation"): the
// tessellated triangles are only a close approximation of P(u, v) = S + H·h·N between their vertices,
// so a pixel's interpolated uv is not where its view ray meets the displaced surface. Newton steps
// on P(u + a, v + b) = eye + t·dir, linearised with the forward differences the thesis takes for its
// normals, move uv onto the true hit; each step is limited to a few pixels' worth of uv so it stays
// on the bump the triangle approximates. Costs 3 evaluations of the graph per step and 4 for the
// normal (the thesis's normal: 3). Needs lib/surface.glsl, the material and
// lib/displaced_surface.glsl before it.
#ifndef RELEVO_LIB_TRUE_SURFACE_GLSL
#define RELEVO_LIB_TRUE_SURFACE_GLSL

uniform int u_refineSteps;  // Newton steps per pixel; 0: the interpolated uv (the thesis)
const float kRefineMinSegmentPixels = 1.5;

// The displaced point and its forward-difference derivatives at uv.
void relevo_displacedFrame(vec2 uv, float epsilon, out vec3 p, out vec3 pu, out vec3 pv) {
    p = relevo_displacedPoint(uv);
    pu = (relevo_displacedPoint(uv + vec2(epsilon, 0.0)) - p) / epsilon;
    pv = (relevo_displacedPoint(uv + vec2(0.0, epsilon)) - p) / epsilon;
}

// uv moved onto the ray from eyeObject towards the pixel (segmentPixels: the patch's longest triangle
// edge on screen); normalOut is the displaced surface's
// normal there (fallbackNormal where the frame degenerates, as at the sphere's poles), pointOut the
// displaced point (object space).
vec2 relevo_refineToTrueSurface(vec2 uv, vec3 eyeObject, vec3 pixelObject, float epsilon, vec3 fallbackNormal,
                                float segmentPixels, out vec3 normalOut, out vec3 pointOut) {
    vec3 dir = normalize(pixelObject - eyeObject);
    vec2 maxStep = 3.0 * max(fwidth(uv), vec2(1e-7));
    // Triangles of about a pixel already put every pixel within a pixel of its true hit: no steps.
    int steps = segmentPixels > kRefineMinSegmentPixels ? min(u_refineSteps, 4) : 0;
    for (int k = 0; k < steps; ++k) {
        vec3 p, pu, pv;
        relevo_displacedFrame(uv, epsilon, p, pu, pv);
        // Solve pu·a + pv·b − dir·t = eye − p (Cramer's rule).
        vec3 rhs = eyeObject - p;
        float det = dot(pu, cross(pv, -dir));
        if (abs(det) < 1e-12) break;
        vec2 step = vec2(dot(rhs, cross(pv, -dir)), dot(pu, cross(rhs, -dir))) / det;
        uv += clamp(step, -maxStep, maxStep);
    }
    // The normal from central differences: second-order accurate where the forward ones that
    // steered the steps are first-order (on ridge the median error drops from 1.2° to 0.2°).
    vec3 pu0 = relevo_displacedPoint(uv - vec2(epsilon, 0.0)), pu1 = relevo_displacedPoint(uv + vec2(epsilon, 0.0));
    vec3 pv0 = relevo_displacedPoint(uv - vec2(0.0, epsilon)), pv1 = relevo_displacedPoint(uv + vec2(0.0, epsilon));
    vec3 c = cross(pu1 - pu0, pv1 - pv0);
    float len = length(c);
    normalOut = len > 1e-20 ? c / len : fallbackNormal;
    pointOut = 0.25 * ((pu0 + pu1) + (pv0 + pv1));  // P(uv) to O(ε²)
    return uv;
}

#endif  // RELEVO_LIB_TRUE_SURFACE_GLSL
