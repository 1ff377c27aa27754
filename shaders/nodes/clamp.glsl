// Node 'clamp': min(max(x, min), max)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_clamp(float x, float min_, float max_, out float out_) { out_ = min(max(x, min_), max_); }
void node_clamp(vec2 x, float min_, float max_, out vec2 out_) { out_ = min(max(x, min_), max_); }
void node_clamp(vec3 x, float min_, float max_, out vec3 out_) { out_ = min(max(x, min_), max_); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
// The derivative passes where min ≤ x ≤ max, as min(max(x, min), max) with a's derivative at ties.
void node_clamp_jet(vec3 x, float min_, float max_, out vec3 out_) {
    out_ = relevo_jetChain(x, min(max(x.x, min_), max_), step(min_, x.x) * step(x.x, max_));
}
void node_clamp_jet(mat3x2 x, float min_, float max_, out mat3x2 out_) {
    out_ = relevo_jetChain(x, min(max(x[0], min_), max_), step(min_, x[0]) * step(x[0], vec2(max_)));
}
void node_clamp_jet(mat3 x, float min_, float max_, out mat3 out_) {
    out_ = relevo_jetChain(x, min(max(x[0], min_), max_), step(min_, x[0]) * step(x[0], vec3(max_)));
}
