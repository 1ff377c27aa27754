// Node 'fbm': Σ amplitude·gainⁱ · noise(frequency·lacunarityⁱ · p)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/fractal.glsl"

void node_fbm(vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain, out float result) {
    result = relevo_fbm(p, frequency, amplitude, octaves, lacunarity, gain);
}
