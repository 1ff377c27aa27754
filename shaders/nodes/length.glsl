// Node 'length': |v|; its derivative at v = 0 is 0 (C++ twin: core/nodes/vector_math_nodes.cpp)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
void node_length(vec3 v, out float value) { value = relevo_length3(v); }

// Its jet.
void node_length_jet(mat3 v, out vec3 value) { value = relevo_length3Jet(v); }
