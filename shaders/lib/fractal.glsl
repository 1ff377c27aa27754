// Fractal sums of noise, in the same operation order as core/noise_functions.cpp.
#pragma relevo include "lib/noise.glsl"

// Octave counts are validated to [1, 16] on load; the bound here keeps a bad uniform from hanging the GPU.
const int RELEVO_MAX_OCTAVES = 16;

float relevo_fbm(vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain) {
    float sum = 0.0, freq = frequency, amp = amplitude;
    for (int i = 0; i < min(octaves, RELEVO_MAX_OCTAVES); ++i) {
        sum += amp * relevo_noise(p * freq);
        freq *= lacunarity;
        amp *= gain;
    }
    return sum;
}

float relevo_turbulence(vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain) {
    float sum = 0.0, freq = frequency, amp = amplitude;
    for (int i = 0; i < min(octaves, RELEVO_MAX_OCTAVES); ++i) {
        sum += amp * abs(relevo_noise(p * freq));
        freq *= lacunarity;
        amp *= gain;
    }
    return sum;
}

// The thesis's ridgedmf: each octave (offset − |noise|)² weighted by the previous one.
float relevo_ridged(vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain, float offset) {
    float sum = 0.0, freq = frequency, amp = amplitude, prev = 1.0;
    for (int i = 0; i < min(octaves, RELEVO_MAX_OCTAVES); ++i) {
        float n = offset - abs(relevo_noise(p * freq));
        n = n * n;
        sum += n * amp * prev;
        prev = n;
        freq *= lacunarity;
        amp *= gain;
    }
    return sum;
}
