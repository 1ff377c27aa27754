// Helpers of the cheap ALU nodes (shaping, vector math, patterns, colour): float-jet versions of the
// functions their C++ twins run on dual numbers (core/nodes/alu_support.h), with the same branch
// choices (a tie takes the first argument; floor and comparisons follow the value), the per-component
// plumbing of generic jets, and the cell hash of core/nodes/alu_support.h cellHash.
#ifndef RELEVO_LIB_ALU_GLSL
#define RELEVO_LIB_ALU_GLSL
#pragma relevo include "lib/jet.glsl"

const float RELEVO_ALU_PI = 3.14159265358979;
const float RELEVO_ALU_SQRT3 = 1.7320508075688772;

vec3 relevo_jetFloor(vec3 x) { return vec3(floor(x.x), 0.0, 0.0); }
vec3 relevo_jetAbs(vec3 x) { return x.x < 0.0 ? -x : x; }
vec3 relevo_jetMin(vec3 a, vec3 b) { return b.x < a.x ? b : a; }
vec3 relevo_jetMax(vec3 a, vec3 b) { return a.x < b.x ? b : a; }
vec3 relevo_jetClamp(vec3 x, float lo, float hi) { return relevo_jetMin(relevo_jetMax(x, vec3(lo, 0.0, 0.0)), vec3(hi, 0.0, 0.0)); }
vec3 relevo_jetSqrt(vec3 x) {
    float s = sqrt(max(x.x, 0.0));
    return vec3(s, s > 0.0 ? x.yz / (2.0 * s) : vec2(0.0));
}
vec3 relevo_jetSin(vec3 x) { return vec3(sin(x.x), cos(x.x) * x.yz); }
vec3 relevo_jetCos(vec3 x) { return vec3(cos(x.x), -sin(x.x) * x.yz); }
vec3 relevo_jetAtan2(vec3 y, vec3 x) {
    float r2 = x.x * x.x + y.x * y.x;
    return vec3(atan(y.x, x.x), r2 > 0.0 ? (x.x * y.yz - y.x * x.yz) / r2 : vec2(0.0));
}

// t²(3 − 2t) of t clamped to [0, 1], and smoothstep with edges in either order.
float relevo_unitSmoothstep(float t) {
    float u = clamp(t, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
}
vec3 relevo_unitSmoothstepJet(vec3 t) {
    vec3 u = relevo_jetClamp(t, 0.0, 1.0);
    return relevo_jetChain(u, u.x * u.x * (3.0 - 2.0 * u.x), 6.0 * u.x * (1.0 - u.x));
}
float relevo_smoothstepOf(float e0, float e1, float x) { return relevo_unitSmoothstep((x - e0) / (e1 - e0)); }
vec3 relevo_smoothstepOfJet(float e0, float e1, vec3 x) { return relevo_unitSmoothstepJet((x - vec3(e0, 0.0, 0.0)) / (e1 - e0)); }

// Components of generic jets as float jets, and back.
vec3 relevo_jetAt(mat3x2 m, int i) { return vec3(m[0][i], m[1][i], m[2][i]); }
vec3 relevo_jetAt(mat3 m, int i) { return vec3(m[0][i], m[1][i], m[2][i]); }
mat3x2 relevo_jetVec2(vec3 x, vec3 y) { return mat3x2(vec2(x.x, y.x), vec2(x.y, y.y), vec2(x.z, y.z)); }
mat3 relevo_jetVec3(vec3 x, vec3 y, vec3 z) { return mat3(vec3(x.x, y.x, z.x), vec3(x.y, y.y, z.y), vec3(x.z, y.z, z.z)); }

// |v| = √(v · v), and its jet (v · v') / |v|, 0 at v = 0.
float relevo_length3(vec3 v) { return sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
vec3 relevo_length3Jet(mat3 v) {
    float l = relevo_length3(v[0]);
    return vec3(l, l > 0.0 ? vec2(dot(v[0], v[1]), dot(v[0], v[2])) / l : vec2(0.0));
}

// A cell index ⌊x⌋ held within ±2²⁹ (as cellOf).
float relevo_cellOf(float x) { return clamp(floor(x), -536870912.0, 536870912.0); }
// The 32-bit hash of a 2D cell, in [0, 1] (cellHash).
float relevo_cellHash(float i, float j) {
    uint h = uint(int(i)) * 0x8da6b343u ^ uint(int(j)) * 0xd8163841u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h & 0xffffffu) / 16777215.0;
}

#endif  // RELEVO_LIB_ALU_GLSL
