// Node 'value_noise_2d': amplitude · value(frequency · uv + offset, 0)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/value_noise.glsl"

void node_value_noise_2d(vec2 uv, float frequency, float amplitude, vec2 offset, out float out_) {
    out_ = amplitude * relevo_valueNoise(vec3(uv * frequency + offset, 0.0));
}

void node_value_noise_2d_jet(mat3x2 uv, float frequency, float amplitude, vec2 offset, out vec3 out_) {
    vec3 gradient;
    float n = relevo_valueNoiseGradient(vec3(uv[0] * frequency + offset, 0.0), gradient);
    out_ = amplitude * vec3(n, frequency * dot(gradient.xy, uv[1]), frequency * dot(gradient.xy, uv[2]));
}
