// Node 'mix': a · (1 − t) + b · t
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_mix(float a, float b, float t, out float out_) { out_ = a * (1.0 - t) + b * t; }
void node_mix(vec2 a, vec2 b, vec2 t, out vec2 out_) { out_ = a * (1.0 - t) + b * t; }
void node_mix(vec3 a, vec3 b, vec3 t, out vec3 out_) { out_ = a * (1.0 - t) + b * t; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_mix_jet(vec3 a, vec3 b, vec3 t, out vec3 out_) {
    out_ = relevo_jetMul(a, relevo_jetConstant(1.0) - t) + relevo_jetMul(b, t);
}
void node_mix_jet(mat3x2 a, mat3x2 b, mat3x2 t, out mat3x2 out_) {
    out_ = relevo_jetMul(a, relevo_jetConstant(vec2(1.0)) - t) + relevo_jetMul(b, t);
}
void node_mix_jet(mat3 a, mat3 b, mat3 t, out mat3 out_) {
    out_ = relevo_jetMul(a, relevo_jetConstant(vec3(1.0)) - t) + relevo_jetMul(b, t);
}
