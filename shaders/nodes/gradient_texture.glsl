// Node 'gradient_texture': Blender's Gradient Texture, clamped to [0, 1] (C++ twin: core/nodes/pattern_nodes.cpp).
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// Written once on float jets (lib/alu.glsl); the value functions run them with zero derivatives.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
vec3 relevo_gradientJet(mat3 vector, int gradientType) {
    vec3 x = relevo_jetAt(vector, 0), y = relevo_jetAt(vector, 1), z = relevo_jetAt(vector, 2);
    vec3 f;
    if (gradientType == 0) {
        f = x;
    } else if (gradientType == 1) {
        vec3 r = relevo_jetMax(x, vec3(0.0));
        f = relevo_jetMul(r, r);
    } else if (gradientType == 2) {
        vec3 r = relevo_jetClamp(x, 0.0, 1.0);
        vec3 t = relevo_jetMul(r, r);
        f = 3.0 * t - relevo_jetMul(2.0 * t, r);
    } else if (gradientType == 3) {
        f = (x + y) * 0.5;
    } else if (gradientType <= 5) {
        vec3 r = relevo_jetMax(vec3(0.999999, 0.0, 0.0) - relevo_jetSqrt(relevo_jetMul(x, x) + relevo_jetMul(y, y) + relevo_jetMul(z, z)), vec3(0.0));
        f = gradientType == 5 ? relevo_jetMul(r, r) : r;
    } else {
        f = relevo_jetAtan2(y, x) / (2.0 * RELEVO_ALU_PI) + vec3(0.5, 0.0, 0.0);
    }
    return relevo_jetClamp(f, 0.0, 1.0);
}
void node_gradient_texture_jet(mat3 vector, int gradient_type, out vec3 fac) { fac = relevo_gradientJet(vector, gradient_type); }
void node_gradient_texture(vec3 vector, int gradient_type, out float fac) { fac = relevo_gradientJet(relevo_jetConstant(vector), gradient_type).x; }
