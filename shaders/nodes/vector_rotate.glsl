// Node 'vector_rotate': Rodrigues' rotation by angle about the normalised axis through center (C++ twin:
// core/nodes/vector_math_nodes.cpp).
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
void node_vector_rotate(vec3 vector, vec3 center, float angle, vec3 axis, out vec3 vector_) {
    vec3 k = normalize(axis), p = vector - center;
    float c = cos(angle), s = sin(angle);
    vector_ = p * c + cross(k, p) * s + k * (dot(k, p) * (1.0 - c)) + center;
}

// Its jet: the rotation is linear in p = vector − center, plus the angle's derivative times dR/dθ p.
void node_vector_rotate_jet(mat3 vector, mat3 center, vec3 angle, vec3 axis, out mat3 vector_) {
    vec3 k = normalize(axis);
    float c = cos(angle.x), s = sin(angle.x);
    mat3 p = vector - center;
    mat3 r;
    for (int i = 0; i < 3; ++i) r[i] = p[i] * c + cross(k, p[i]) * s + k * (dot(k, p[i]) * (1.0 - c));
    vec3 turn = -p[0] * s + cross(k, p[0]) * c + k * (dot(k, p[0]) * s);  // dR/dθ p
    vector_ = mat3(r[0] + center[0], r[1] + turn * angle.y + center[1], r[2] + turn * angle.z + center[2]);
}
