// Node 'mix_color': Blender's Mix (colour) with Cycles' blend formulas (C++ twin: core/nodes/color_nodes.cpp).
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
vec3 relevo_lerpJet(vec3 a, vec3 b, vec3 t) { return relevo_jetMul(a, vec3(1.0, 0.0, 0.0) - t) + relevo_jetMul(b, t); }
// One channel: 0 mix, 1 darken, 2 multiply, 3 lighten, 4 screen, 5 add, 6 subtract, 7 difference, 8 overlay, 9 soft light.
vec3 relevo_blendJet(int mode, vec3 a, vec3 b, vec3 t) {
    vec3 one = vec3(1.0, 0.0, 0.0);
    vec3 tm = one - t;
    if (mode == 1) return relevo_jetMul(relevo_jetMin(a, b), t) + relevo_jetMul(a, tm);
    if (mode == 2) return relevo_lerpJet(a, relevo_jetMul(a, b), t);
    if (mode == 3) return relevo_jetMax(a, relevo_jetMul(b, t));
    if (mode == 4) return one - relevo_jetMul(tm + relevo_jetMul(t, one - b), one - a);
    if (mode == 5) return relevo_lerpJet(a, a + b, t);
    if (mode == 6) return relevo_lerpJet(a, a - b, t);
    if (mode == 7) return relevo_lerpJet(a, relevo_jetAbs(a - b), t);
    if (mode == 8) {
        return a.x < 0.5 ? relevo_jetMul(a, tm + relevo_jetMul(2.0 * t, b))
                         : one - relevo_jetMul(tm + relevo_jetMul(2.0 * t, one - b), one - a);
    }
    if (mode == 9) {
        vec3 screen = one - relevo_jetMul(one - b, one - a);
        return relevo_jetMul(tm, a) + relevo_jetMul(t, relevo_jetMul(relevo_jetMul(one - a, b), a) + relevo_jetMul(a, screen));
    }
    return relevo_lerpJet(a, b, t);
}
void node_mix_color_jet(vec3 fac, mat3 a, mat3 b, int blend_type, int clamp_factor, int clamp_result, out mat3 result) {
    vec3 t = clamp_factor != 0 ? relevo_jetClamp(fac, 0.0, 1.0) : fac;
    vec3 c[3];
    for (int i = 0; i < 3; ++i) {
        c[i] = relevo_blendJet(blend_type, relevo_jetAt(a, i), relevo_jetAt(b, i), t);
        if (clamp_result != 0) c[i] = relevo_jetClamp(c[i], 0.0, 1.0);
    }
    result = relevo_jetVec3(c[0], c[1], c[2]);
}
// The values alone, all three channels at once (the same formulas; the interpreter's value switch and
// the generated value functions compile this, not the jet).
vec3 relevo_blend3(int mode, vec3 a, vec3 b, float t) {
    float tm = 1.0 - t;
    if (mode == 1) return min(a, b) * t + a * tm;
    if (mode == 2) return a * (1.0 - t) + (a * b) * t;
    if (mode == 3) return max(a, b * t);
    if (mode == 4) return 1.0 - (tm + t * (1.0 - b)) * (1.0 - a);
    if (mode == 5) return a * (1.0 - t) + (a + b) * t;
    if (mode == 6) return a * (1.0 - t) + (a - b) * t;
    if (mode == 7) return a * (1.0 - t) + abs(a - b) * t;
    if (mode == 8) return mix(1.0 - (tm + 2.0 * t * (1.0 - b)) * (1.0 - a), a * (tm + 2.0 * t * b), lessThan(a, vec3(0.5)));
    if (mode == 9) return tm * a + t * ((1.0 - a) * b * a + a * (1.0 - (1.0 - b) * (1.0 - a)));
    return a * (1.0 - t) + b * t;
}
void node_mix_color(float fac, vec3 a, vec3 b, int blend_type, int clamp_factor, int clamp_result, out vec3 result) {
    result = relevo_blend3(blend_type, a, b, clamp_factor != 0 ? clamp(fac, 0.0, 1.0) : fac);
    if (clamp_result != 0) result = clamp(result, 0.0, 1.0);
}
