// Node 'combine': a vec3 from three numbers
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_combine(float x, float y, float z, out vec3 out_) { out_ = vec3(x, y, z); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_combine_jet(vec3 x, vec3 y, vec3 z, out mat3 out_) { out_ = transpose(mat3(x, y, z)); }
