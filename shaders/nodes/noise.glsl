// Node 'noise': amplitude · noise(frequency · p + offset)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/noise.glsl"

void node_noise(vec3 p, float frequency, float amplitude, vec3 offset, out float result) {
    result = amplitude * relevo_noise(p * frequency + offset);
}
