// Node 'vector_scale': v · scale (C++ twin: core/nodes/vector_math_nodes.cpp)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
void node_vector_scale(vec3 v, float scale, out vec3 vector) { vector = v * scale; }

// Its jet: (v s)' = v' s + v s'.
void node_vector_scale_jet(mat3 v, vec3 scale, out mat3 vector) {
    vector = mat3(v[0] * scale.x, v[1] * scale.x + v[0] * scale.y, v[2] * scale.x + v[0] * scale.z);
}
