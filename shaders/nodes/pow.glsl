// Node 'pow': max(x, 0) ^ exponent (GLSL leaves negative bases undefined)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_pow(float x, float exponent, out float out_) { out_ = pow(max(x, 0.0), exponent); }
void node_pow(vec2 x, float exponent, out vec2 out_) { out_ = pow(max(x, 0.0), vec2(exponent)); }
void node_pow(vec3 x, float exponent, out vec3 out_) { out_ = pow(max(x, 0.0), vec3(exponent)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
// d/dx max(x, 0)^e = e·x^(e−1) for x > 0 and 0 for x ≤ 0 (the base is clamped there).
float relevo_powSlope(float x, float e) { return x > 0.0 ? e * pow(x, e - 1.0) : 0.0; }
void node_pow_jet(vec3 x, float exponent, out vec3 out_) {
    out_ = relevo_jetChain(x, pow(max(x.x, 0.0), exponent), relevo_powSlope(x.x, exponent));
}
void node_pow_jet(mat3x2 x, float exponent, out mat3x2 out_) {
    vec2 slope = vec2(relevo_powSlope(x[0].x, exponent), relevo_powSlope(x[0].y, exponent));
    out_ = relevo_jetChain(x, pow(max(x[0], 0.0), vec2(exponent)), slope);
}
void node_pow_jet(mat3 x, float exponent, out mat3 out_) {
    vec3 slope = vec3(relevo_powSlope(x[0].x, exponent), relevo_powSlope(x[0].y, exponent), relevo_powSlope(x[0].z, exponent));
    out_ = relevo_jetChain(x, pow(max(x[0], 0.0), vec3(exponent)), slope);
}
