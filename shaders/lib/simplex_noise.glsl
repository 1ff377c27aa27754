// Simplex noise, as core/simplex_noise.cpp (Gustavson's simplexnoise1234 with kernel radius² ½):
// gradients from Perlin's permutation through the lattice hashes; with its analytic gradient.
#pragma relevo include "lib/lattice_hash.glsl"

const float RELEVO_SIMPLEX3_SCALE = 74.0;  // kSimplex3Scale
const float RELEVO_SIMPLEX2_SCALE = 44.0;  // kSimplex2Scale

// One corner's kernel t⁴ (g·d) with t = max(½ − |d|², 0), and its gradient t⁴ g − 8 t³ (g·d) d.
void relevo_simplexCorner(vec3 d, vec3 g, inout float value, inout vec3 gradient) {
    float t = max(0.5 - dot(d, d), 0.0);
    float gd = dot(g, d), t2 = t * t, t4 = t2 * t2;
    value += t4 * gd;
    gradient += t4 * g - 8.0 * t2 * t * gd * d;
}

// Gustavson's 2D directions: the low 3 bits pick (±1, ±2) or (±2, ±1).
vec3 relevo_simplexGradient2(int hash) {
    int h = hash & 7;
    float su = (h & 1) != 0 ? -1.0 : 1.0, sv = (h & 2) != 0 ? -2.0 : 2.0;
    return h < 4 ? vec3(su, sv, 0.0) : vec3(sv, su, 0.0);
}

float relevo_simplex3(vec3 p, out vec3 gradient) {
    const float F3 = 1.0 / 3.0, G3 = 1.0 / 6.0;
    float s = (p.x + p.y + p.z) * F3;
    vec3 cell = floor(p + s);
    float t = (cell.x + cell.y + cell.z) * G3;
    vec3 d0 = p - (cell - t);
    // Which simplex of the skewed cube: the order of d0's components (ties to the earlier axis).
    ivec3 o1, o2;
    if (d0.x >= d0.y) {
        if (d0.y >= d0.z) { o1 = ivec3(1, 0, 0); o2 = ivec3(1, 1, 0); }
        else if (d0.x >= d0.z) { o1 = ivec3(1, 0, 0); o2 = ivec3(1, 0, 1); }
        else { o1 = ivec3(0, 0, 1); o2 = ivec3(1, 0, 1); }
    } else {
        if (d0.y < d0.z) { o1 = ivec3(0, 0, 1); o2 = ivec3(0, 1, 1); }
        else if (d0.x < d0.z) { o1 = ivec3(0, 1, 0); o2 = ivec3(0, 1, 1); }
        else { o1 = ivec3(0, 1, 0); o2 = ivec3(1, 1, 0); }
    }
    vec3 d1 = d0 - vec3(o1) + G3, d2 = d0 - vec3(o2) + 2.0 * G3, d3 = d0 - 1.0 + 3.0 * G3;
    ivec3 c = ivec3(cell) & 255;
    float value = 0.0;
    gradient = vec3(0.0);
    relevo_simplexCorner(d0, relevo_gradVector(relevo_hash3(c)), value, gradient);
    relevo_simplexCorner(d1, relevo_gradVector(relevo_hash3(c + o1)), value, gradient);
    relevo_simplexCorner(d2, relevo_gradVector(relevo_hash3(c + o2)), value, gradient);
    relevo_simplexCorner(d3, relevo_gradVector(relevo_hash3(c + 1)), value, gradient);
    gradient *= RELEVO_SIMPLEX3_SCALE;
    return RELEVO_SIMPLEX3_SCALE * value;
}

// The 2D noise of (p.x, p.y); gradient.z = 0.
float relevo_simplex2(vec2 p, out vec3 gradient) {
    const float F2 = 0.36602540378443865, G2 = 0.21132486540518713;  // (√3 − 1)/2, (3 − √3)/6
    float s = (p.x + p.y) * F2;
    vec2 cell = floor(p + s);
    float t = (cell.x + cell.y) * G2;
    vec2 d0 = p - (cell - t);
    ivec2 o1 = d0.x > d0.y ? ivec2(1, 0) : ivec2(0, 1);
    vec2 d1 = d0 - vec2(o1) + G2, d2 = d0 - 1.0 + 2.0 * G2;
    ivec2 c = ivec2(cell) & 255;
    float value = 0.0;
    gradient = vec3(0.0);
    relevo_simplexCorner(vec3(d0, 0.0), relevo_simplexGradient2(relevo_hash2(c)), value, gradient);
    relevo_simplexCorner(vec3(d1, 0.0), relevo_simplexGradient2(relevo_hash2(c + o1)), value, gradient);
    relevo_simplexCorner(vec3(d2, 0.0), relevo_simplexGradient2(relevo_hash2(c + 1)), value, gradient);
    gradient *= RELEVO_SIMPLEX2_SCALE;
    return RELEVO_SIMPLEX2_SCALE * value;
}
