// Colour ramps and float curves over arrays of stops or points: the GLSL twin of core/ramp_curve.cpp
// (the reference; the comments there say why each choice is made).
#ifndef RELEVO_RAMP_CURVE_GLSL
#define RELEVO_RAMP_CURVE_GLSL

const int RELEVO_RAMP_SLOTS = 8;

// The colour at t and d colour / dt. interpolation: 0 linear, 1 constant, 2 ease.
vec3 relevo_colorRamp(float t, int interpolation, int stops, float p[RELEVO_RAMP_SLOTS], vec3 c[RELEVO_RAMP_SLOTS], out vec3 slope) {
    int n = clamp(stops, 2, RELEVO_RAMP_SLOTS);
    slope = vec3(0.0);
    if (t < p[0]) return c[0];
    vec3 color = c[n - 1];
    bool found = false;
    for (int i = 0; i < RELEVO_RAMP_SLOTS - 1; ++i) {
        if (found || i + 1 >= n || t >= p[i + 1]) continue;
        found = true;
        if (interpolation == 1) {
            color = c[i];
        } else {
            float h = p[i + 1] - p[i], f = (t - p[i]) / h;
            bool ease = interpolation == 2;
            float w = ease ? f * f * (3.0 - 2.0 * f) : f;
            float dw = (ease ? 6.0 * f * (1.0 - f) : 1.0) / h;
            color = c[i] + (c[i + 1] - c[i]) * w;
            slope = (c[i + 1] - c[i]) * dw;
        }
    }
    return color;
}

float relevo_curveSecant(vec2 a, vec2 b) { return (b.y - a.y) / (b.x - a.x); }
float relevo_curveTangent(vec2 p[RELEVO_RAMP_SLOTS], int n, int k) {
    if (k == 0) return relevo_curveSecant(p[0], p[1]);
    if (k == n - 1) return relevo_curveSecant(p[n - 2], p[n - 1]);
    float d0 = relevo_curveSecant(p[k - 1], p[k]), d1 = relevo_curveSecant(p[k], p[k + 1]);
    return d0 * d1 > 0.0 ? 2.0 * d0 * d1 / (d0 + d1) : 0.0;
}

// The monotone cubic through the points and its derivative.
float relevo_floatCurve(float x, int points, vec2 p[RELEVO_RAMP_SLOTS], out float slope) {
    int n = clamp(points, 2, RELEVO_RAMP_SLOTS);
    slope = 0.0;
    if (x <= p[0].x) return p[0].y;
    if (x >= p[n - 1].x) return p[n - 1].y;
    int k = 0;
    for (int i = 1; i < RELEVO_RAMP_SLOTS - 1; ++i)
        if (i + 1 < n && x >= p[i].x) k = i;
    float h = p[k + 1].x - p[k].x, t = (x - p[k].x) / h;
    float m0 = relevo_curveTangent(p, n, k) * h, m1 = relevo_curveTangent(p, n, k + 1) * h;
    float t2 = t * t, t3 = t2 * t;
    slope = ((6.0 * t2 - 6.0 * t) * p[k].y + (3.0 * t2 - 4.0 * t + 1.0) * m0 + (-6.0 * t2 + 6.0 * t) * p[k + 1].y + (3.0 * t2 - 2.0 * t) * m1) / h;
    return (2.0 * t3 - 3.0 * t2 + 1.0) * p[k].y + (t3 - 2.0 * t2 + t) * m0 + (-2.0 * t3 + 3.0 * t2) * p[k + 1].y + (t3 - t2) * m1;
}

#endif  // RELEVO_RAMP_CURVE_GLSL
