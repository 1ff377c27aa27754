// Node 'dot_product': a · b (C++ twin: core/nodes/vector_math_nodes.cpp)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
void node_dot_product(vec3 a, vec3 b, out float value) { value = a.x * b.x + a.y * b.y + a.z * b.z; }

// Its jet: (a · b)' = a' · b + a · b'.
void node_dot_product_jet(mat3 a, mat3 b, out vec3 value) {
    value = vec3(dot(a[0], b[0]), dot(a[1], b[0]) + dot(a[0], b[1]), dot(a[2], b[0]) + dot(a[0], b[2]));
}
