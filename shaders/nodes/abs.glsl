// Node 'abs': |x|
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_abs(float x, out float out_) { out_ = abs(x); }
void node_abs(vec2 x, out vec2 out_) { out_ = abs(x); }
void node_abs(vec3 x, out vec3 out_) { out_ = abs(x); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_abs_jet(vec3 x, out vec3 out_) { out_ = relevo_jetChain(x, abs(x.x), sign(x.x)); }
void node_abs_jet(mat3x2 x, out mat3x2 out_) { out_ = relevo_jetChain(x, abs(x[0]), sign(x[0])); }
void node_abs_jet(mat3 x, out mat3 out_) { out_ = relevo_jetChain(x, abs(x[0]), sign(x[0])); }
