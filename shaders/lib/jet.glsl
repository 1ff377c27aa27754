// Jets: a value with its derivatives along two tangent directions of the surface (forward-mode
// differentiation, docs/MATH.md "Derivatives of the node library and the exact displaced normal").
// A float jet is a vec3 (value, d/dt1, d/dt2); a vec2 jet a mat3x2 and a vec3 jet a mat3, column 0
// the value and columns 1 and 2 its derivatives. Sums, differences and scaling by a constant are
// GLSL's own operators on these types; the rest is here.
#ifndef RELEVO_LIB_JET_GLSL
#define RELEVO_LIB_JET_GLSL

vec3 relevo_jetConstant(float c) { return vec3(c, 0.0, 0.0); }
mat3x2 relevo_jetConstant(vec2 c) { return mat3x2(c, vec2(0.0), vec2(0.0)); }
mat3 relevo_jetConstant(vec3 c) { return mat3(c, vec3(0.0), vec3(0.0)); }

// f(x) with f'(x) given componentwise: the chain rule.
vec3 relevo_jetChain(vec3 x, float f, float df) { return vec3(f, df * x.yz); }
mat3x2 relevo_jetChain(mat3x2 x, vec2 f, vec2 df) { return mat3x2(f, df * x[1], df * x[2]); }
mat3 relevo_jetChain(mat3 x, vec3 f, vec3 df) { return mat3(f, df * x[1], df * x[2]); }

// Componentwise products and quotients.
vec3 relevo_jetMul(vec3 a, vec3 b) { return vec3(a.x * b.x, a.x * b.yz + b.x * a.yz); }
mat3x2 relevo_jetMul(mat3x2 a, mat3x2 b) { return mat3x2(a[0] * b[0], a[0] * b[1] + b[0] * a[1], a[0] * b[2] + b[0] * a[2]); }
mat3 relevo_jetMul(mat3 a, mat3 b) { return mat3(a[0] * b[0], a[0] * b[1] + b[0] * a[1], a[0] * b[2] + b[0] * a[2]); }
// (a / b)' = (a' − q b') / b with q = a / b.
vec3 relevo_jetDiv(vec3 a, vec3 b) {
    float q = a.x / b.x;
    return vec3(q, (a.yz - q * b.yz) / b.x);
}
mat3x2 relevo_jetDiv(mat3x2 a, mat3x2 b) {
    vec2 q = a[0] / b[0];
    return mat3x2(q, (a[1] - q * b[1]) / b[0], (a[2] - q * b[2]) / b[0]);
}
mat3 relevo_jetDiv(mat3 a, mat3 b) {
    vec3 q = a[0] / b[0];
    return mat3(q, (a[1] - q * b[1]) / b[0], (a[2] - q * b[2]) / b[0]);
}

// a where pick is true, else b, value and derivatives together (min, max).
vec3 relevo_jetSelect(bool pick, vec3 a, vec3 b) { return pick ? a : b; }
mat3x2 relevo_jetSelect(bvec2 pick, mat3x2 a, mat3x2 b) {
    return mat3x2(mix(b[0], a[0], pick), mix(b[1], a[1], pick), mix(b[2], a[2], pick));
}
mat3 relevo_jetSelect(bvec3 pick, mat3 a, mat3 b) {
    return mat3(mix(b[0], a[0], pick), mix(b[1], a[1], pick), mix(b[2], a[2], pick));
}

// Splats (the only implicit conversion, float → vecN) and a component of a vec3 jet.
mat3x2 relevo_jetSplat2(vec3 x) { return mat3x2(vec2(x.x), vec2(x.y), vec2(x.z)); }
mat3 relevo_jetSplat3(vec3 x) { return mat3(vec3(x.x), vec3(x.y), vec3(x.z)); }
vec3 relevo_jetComponent(mat3 v, int i) { return vec3(v[0][i], v[1][i], v[2][i]); }
// Padded to a vec3 jet with zeros (probes).
mat3 relevo_jetPad3(vec3 x) { return mat3(vec3(x.x, 0.0, 0.0), vec3(x.y, 0.0, 0.0), vec3(x.z, 0.0, 0.0)); }
mat3 relevo_jetPad3(mat3x2 x) { return mat3(vec3(x[0], 0.0), vec3(x[1], 0.0), vec3(x[2], 0.0)); }

#endif  // RELEVO_LIB_JET_GLSL
