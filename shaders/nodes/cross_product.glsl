// Node 'cross_product': a × b (C++ twin: core/nodes/vector_math_nodes.cpp)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
void node_cross_product(vec3 a, vec3 b, out vec3 vector) { vector = cross(a, b); }

// Its jet: (a × b)' = a' × b + a × b'.
void node_cross_product_jet(mat3 a, mat3 b, out mat3 vector) {
    vector = mat3(cross(a[0], b[0]), cross(a[1], b[0]) + cross(a[0], b[1]), cross(a[2], b[0]) + cross(a[0], b[2]));
}
