// Node 'output': the material output; the generator reads its inputs directly, this exists for probes
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_output(float displacement, vec3 base_color) {}

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_output_jet(vec3 displacement, mat3 base_color) {}
