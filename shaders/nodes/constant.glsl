// Node 'constant': a constant number (a uniform, so editing it never recompiles)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_constant(float value, out float out_) { out_ = value; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_constant_jet(float value, out vec3 out_) { out_ = relevo_jetConstant(value); }
