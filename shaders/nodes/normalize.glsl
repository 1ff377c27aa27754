// Node 'normalize': v / |v|; the zero vector gives 0 with derivative 0 (C++ twin: core/nodes/vector_math_nodes.cpp)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
void node_normalize(vec3 v, out vec3 vector) {
    float l = relevo_length3(v);
    vector = l == 0.0 ? vec3(0.0) : v / l;
}

// Its jet: (v / l)' = (v' − (v / l) l') / l.
void node_normalize_jet(mat3 v, out mat3 vector) {
    vec3 l = relevo_length3Jet(v);
    if (l.x == 0.0) {
        vector = mat3(0.0);
        return;
    }
    vec3 n = v[0] / l.x;
    vector = mat3(n, (v[1] - n * l.y) / l.x, (v[2] - n * l.z) / l.x);
}
