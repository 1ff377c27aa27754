// Node 'remap': [inMin, inMax] → [outMin, outMax], unclamped
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_remap(float x, float inMin, float inMax, float outMin, float outMax, out float out_) { out_ = outMin + (x - inMin) * (outMax - outMin) / (inMax - inMin); }
void node_remap(vec2 x, float inMin, float inMax, float outMin, float outMax, out vec2 out_) { out_ = outMin + (x - inMin) * (outMax - outMin) / (inMax - inMin); }
void node_remap(vec3 x, float inMin, float inMax, float outMin, float outMax, out vec3 out_) { out_ = outMin + (x - inMin) * (outMax - outMin) / (inMax - inMin); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_remap_jet(vec3 x, float inMin, float inMax, float outMin, float outMax, out vec3 out_) {
    out_ = relevo_jetChain(x, outMin + (x.x - inMin) * (outMax - outMin) / (inMax - inMin), (outMax - outMin) / (inMax - inMin));
}
void node_remap_jet(mat3x2 x, float inMin, float inMax, float outMin, float outMax, out mat3x2 out_) {
    out_ = relevo_jetChain(x, outMin + (x[0] - inMin) * (outMax - outMin) / (inMax - inMin), vec2((outMax - outMin) / (inMax - inMin)));
}
void node_remap_jet(mat3 x, float inMin, float inMax, float outMin, float outMax, out mat3 out_) {
    out_ = relevo_jetChain(x, outMin + (x[0] - inMin) * (outMax - outMin) / (inMax - inMin), vec3((outMax - outMin) / (inMax - inMin)));
}
