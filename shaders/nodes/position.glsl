// Node 'position': the undisplaced object-space surface point
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_position(vec3 posObject, vec2 uv, vec3 normalObject, out vec3 out_) { out_ = posObject; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_position_jet(mat3 posObject, mat3x2 uv, mat3 normalObject, out mat3 out_) { out_ = posObject; }
