// Node 'simplex': amplitude · simplex(frequency · p + offset)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/simplex_noise.glsl"

void node_simplex(vec3 p, float frequency, float amplitude, vec3 offset, out float result) {
    vec3 gradient;
    result = amplitude * relevo_simplex3(p * frequency + offset, gradient);
}

void node_simplex_jet(mat3 p, float frequency, float amplitude, vec3 offset, out vec3 result) {
    vec3 gradient;
    float n = relevo_simplex3(p[0] * frequency + offset, gradient);
    result = amplitude * vec3(n, frequency * dot(gradient, p[1]), frequency * dot(gradient, p[2]));
}
