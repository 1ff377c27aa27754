// Screen-space adaptive tessellation levels and patch culling for the surface TCS
// (docs/ARCHITECTURE.md, "Adaptive tessellation"). Needs lib/surface.glsl and lib/transform.glsl.
//
// Levels: each outer level comes from its edge alone, as its largest on-screen length over every
// shape the displaced edge can take (after Cantlay 2011, measured on the displaced bounds): each end
// point may sit anywhere between the guaranteed height bounds, but the two cannot differ by more
// than the slope bound allows over the edge's length (|h(A) − h(B)| ≤ rate · |A − B|). So relief
// seen from the side counts, relief seen head-on does not, and smooth relief does not inflate
// short edges. Both patches that share an edge compute it from the same corner values with the
// same operations, so they agree bit for bit and no crack opens. A detail cap keeps flat materials
// cheap close up: no edge gets more than kSamplesPerWavelength segments per wavelength of the
// graph's highest spatial frequency.
#ifndef RELEVO_LIB_ADAPTIVE_LEVELS_GLSL
#define RELEVO_LIB_ADAPTIVE_LEVELS_GLSL

uniform float u_pixelsPerEdge;     // target length of a triangle edge on screen
uniform vec2 u_viewportSize;       // pixels
uniform float u_detailFrequency;   // highest spatial frequency of h, cycles per object unit; 0: no cap
uniform float u_heightRate;        // bound on |grad h| per object unit; < 0: unknown (no back-patch culling)
uniform int u_cullPatches;         // 1: frustum and back-patch culling
uniform float u_heightScale;       // H
uniform vec2 u_heightBounds;       // guaranteed [lo, hi] of h (the POM shell: its top, twice)

const float kSamplesPerWavelength = 8.0;

// A world point in pixels; w ≤ 0 (at or behind the eye) gives a far-away point, so the edge gets
// the finest level and is never undersampled.
vec2 relevo_toPixels(vec3 world) {
    vec4 clip = u_viewProjection * vec4(world, 1.0);
    return clip.w > 1e-6 ? (clip.xy / clip.w) * (0.5 * u_viewportSize) : vec2(1e30);
}

// An edge from corner A to corner B: mid-height world positions and half the shell's thickness
// along each corner's normal (surface.vert). Returns (level, on-screen length in pixels).
vec2 relevo_edgeLevel(vec3 midA, vec3 halfA, vec3 midB, vec3 halfB, float maxLevel) {
    float chord = distance(midA, midB);
    float thickness = u_heightScale * (u_heightBounds.y - u_heightBounds.x);
    float k = u_heightRate >= 0.0 && thickness > 0.0 ? min(1.0, u_heightScale * u_heightRate * chord / thickness) : 1.0;
    vec2 la = relevo_toPixels(midA - k * halfA), ha = relevo_toPixels(midA + k * halfA);
    vec2 lb = relevo_toPixels(midB - k * halfB), hb = relevo_toPixels(midB + k * halfB);
    float pixels = max(max(distance(la, lb), distance(ha, hb)), max(distance(la, hb), distance(ha, lb)));
    float level = pixels / u_pixelsPerEdge;
    if (u_detailFrequency > 0.0) level = min(level, chord * u_detailFrequency * kSamplesPerWavelength);
    return vec2(clamp(level, 1.0, maxLevel), pixels);
}

// Whether a sphere lies wholly outside one of the six clip planes (Gribb–Hartmann extraction).
bool relevo_sphereOutsideFrustum(vec3 centre, float radius) {
    mat4 m = transpose(u_viewProjection);
    vec4 planes[6] = vec4[6](m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[3] + m[2], m[3] - m[2]);
    for (int i = 0; i < 6; ++i)
        if (dot(planes[i].xyz, centre) + planes[i].w < -radius * length(planes[i].xyz)) return true;
    return false;
}

// Whether every point of the displaced patch faces away from the eye. Only for the closed surfaces
// (sphere, torus) seen from outside their displaced shell, where a back-facing point is always
// hidden behind a front-facing one, so culling it changes no pixel. The displaced normal stays
// within beta of the centre normal: alpha from the surface's curvature over the patch, plus the
// steepest slope H |grad h| / (1 − H max|h| κ) the bounds allow.
bool relevo_patchFacesAway(vec3 centre, vec3 normalWorld, float radius, float patchArc, float maxDisplacement,
                           vec3 eyeObject) {
    if (u_heightRate < 0.0 || (u_surface != 0 && u_surface != 2)) return false;
    float curvature = relevo_surfaceMaxCurvature();
    float unfolded = 1.0 - maxDisplacement * curvature;
    if (unfolded <= 0.0) return false;
    // The eye must be outside the displaced shell: beyond r + max displacement from the sphere's
    // centre, or from the torus's centre circle beyond its tube radius + max displacement.
    float eyeClearance = u_surface == 0
        ? length(eyeObject) - u_surfaceShape.x
        : length(vec2(length(eyeObject.xy) - u_surfaceShape.x, eyeObject.z)) - u_surfaceShape.y;
    if (eyeClearance <= maxDisplacement) return false;
    vec3 toEye = u_cameraWorld - centre;
    float dist = length(toEye);
    if (dist <= radius) return false;
    float alpha = patchArc * curvature;
    float slope = atan(u_heightScale * u_heightRate / unfolded);
    float delta = asin(clamp(radius / dist, 0.0, 1.0));
    float angle = acos(clamp(dot(normalWorld, toEye) / dist, -1.0, 1.0));
    return angle - alpha - slope - delta > 0.5 * relevo_surfacePi + 1e-3;
}

#endif  // RELEVO_LIB_ADAPTIVE_LEVELS_GLSL
