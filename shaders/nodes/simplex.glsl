// Node 'simplex': amplitude · simplex(frequency · p + offset)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/simplex_noise.glsl"

void node_simplex(vec3 p, float frequency, float amplitude, vec3 offset, out float out_) {
    vec3 gradient;
    out_ = amplitude * relevo_simplex3(p * frequency + offset, gradient);
}

void node_simplex_jet(mat3 p, float frequency, float amplitude, vec3 offset, out vec3 out_) {
    vec3 gradient;
    float n = relevo_simplex3(p[0] * frequency + offset, gradient);
    out_ = amplitude * vec3(n, frequency * dot(gradient, p[1]), frequency * dot(gradient, p[2]));
}
