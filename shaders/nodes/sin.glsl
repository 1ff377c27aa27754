// Node 'sin': sin(x)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_sin(float x, out float out_) { out_ = sin(x); }
void node_sin(vec2 x, out vec2 out_) { out_ = sin(x); }
void node_sin(vec3 x, out vec3 out_) { out_ = sin(x); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_sin_jet(vec3 x, out vec3 out_) { out_ = relevo_jetChain(x, sin(x.x), cos(x.x)); }
void node_sin_jet(mat3x2 x, out mat3x2 out_) { out_ = relevo_jetChain(x, sin(x[0]), cos(x[0])); }
void node_sin_jet(mat3 x, out mat3 out_) { out_ = relevo_jetChain(x, sin(x[0]), cos(x[0])); }
