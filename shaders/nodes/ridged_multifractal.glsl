// Node 'ridged_multifractal': the thesis's ridgedmf
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/fractal.glsl"

void node_ridged_multifractal(vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain,
                              float offset, out float result) {
    result = relevo_ridged(p, frequency, amplitude, octaves, lacunarity, gain, offset);
}
