// Fractal sums of noise, one octave at a time, in the same operation order as core/noise_functions.cpp.
// The generator runs the octaves of every fractal node whose inputs are ready in one shared loop
// (core/glsl_generator.cpp, "octave groups"): a graph of many fractal nodes then gives the driver a
// few loops, not one per node — sequences of loops are what makes Mesa's LLVM back end slow down
// exponentially (docs/ARCHITECTURE.md, "Bounded shader cost").
#pragma relevo include "lib/noise.glsl"
#pragma relevo include "lib/jet.glsl"

// Octave counts are validated to [1, 16] on load; the bound here keeps a bad uniform from hanging the GPU.
const int RELEVO_MAX_OCTAVES = 16;

// A fractal sum in progress: the sum so far, the next octave's frequency and amplitude, and the
// previous octave's ridge weight (ridged multifractal only).
struct RelevoOctaves {
    float sum, freq, amp, prev;
};
// The same with jets (lib/jet.glsl) for the sum and the weight.
struct RelevoOctaveJets {
    vec3 sum, prev;
    float freq, amp;
};

RelevoOctaves relevo_octavesBegin(float frequency, float amplitude) { return RelevoOctaves(0.0, frequency, amplitude, 1.0); }
RelevoOctaveJets relevo_octaveJetsBegin(float frequency, float amplitude) {
    return RelevoOctaveJets(vec3(0.0), relevo_jetConstant(1.0), frequency, amplitude);
}

void relevo_octaveAdvance(inout RelevoOctaves s, float lacunarity, float gain) {
    s.freq *= lacunarity;
    s.amp *= gain;
}
void relevo_octaveAdvance(inout RelevoOctaveJets s, float lacunarity, float gain) {
    s.freq *= lacunarity;
    s.amp *= gain;
}

// noise(freq · p) as a jet: d noise(freq·p) = freq · ∇noise · dp, the p-derivatives being columns 1 and 2.
vec3 relevo_noiseJet(mat3 p, float freq) {
    vec3 gradient;
    float n = relevo_noiseGradient(p[0] * freq, gradient);
    return vec3(n, freq * dot(gradient, p[1]), freq * dot(gradient, p[2]));
}

// Each octave's rule takes the octave's noise sample n = noise(p · freq) (a jet: relevo_noiseJet), so
// the graph interpreter (shaders/interpreter/) samples once for whichever fractal node it runs.
// fBm: sum += amp · n.
void relevo_fbmAdd(float n, inout RelevoOctaves s) { s.sum += s.amp * n; }
void relevo_fbmAdd(vec3 n, inout RelevoOctaveJets s) { s.sum += s.amp * n; }

// Turbulence: sum += amp · |n|, with |n|' = sign(n) · n' (0 where n = 0).
void relevo_turbulenceAdd(float n, inout RelevoOctaves s) { s.sum += s.amp * abs(n); }
void relevo_turbulenceAdd(vec3 n, inout RelevoOctaveJets s) { s.sum += s.amp * sign(n.x) * n; }

// The thesis's ridgedmf: each octave (offset − |n|)² weighted by the previous one; the chain rule
// runs through the square and through the previous octave's weight.
void relevo_ridgedAdd(float noise, float offset, inout RelevoOctaves s) {
    float n = offset - abs(noise);
    n = n * n;
    s.sum += n * s.amp * s.prev;
    s.prev = n;
}
void relevo_ridgedAdd(vec3 n, float offset, inout RelevoOctaveJets s) {
    vec3 ridge = relevo_jetConstant(offset) - sign(n.x) * n;
    ridge = relevo_jetMul(ridge, ridge);
    s.sum += s.amp * relevo_jetMul(ridge, s.prev);
    s.prev = ridge;
}

// One octave of each at p, for the generated programs' octave loops.
void relevo_fbmOctave(vec3 p, inout RelevoOctaves s) { relevo_fbmAdd(relevo_noise(p * s.freq), s); }
void relevo_fbmOctave(mat3 p, inout RelevoOctaveJets s) { relevo_fbmAdd(relevo_noiseJet(p, s.freq), s); }
void relevo_turbulenceOctave(vec3 p, inout RelevoOctaves s) { relevo_turbulenceAdd(relevo_noise(p * s.freq), s); }
void relevo_turbulenceOctave(mat3 p, inout RelevoOctaveJets s) { relevo_turbulenceAdd(relevo_noiseJet(p, s.freq), s); }
void relevo_ridgedOctave(vec3 p, float offset, inout RelevoOctaves s) { relevo_ridgedAdd(relevo_noise(p * s.freq), offset, s); }
void relevo_ridgedOctave(mat3 p, float offset, inout RelevoOctaveJets s) { relevo_ridgedAdd(relevo_noiseJet(p, s.freq), offset, s); }

// The Perlin family — noise, fBm, turbulence, ridged multifractal — as one fractal sum whose octave
// rule is an argument. Noise is a one-octave fBm whose sample point is shifted by its offset (0 + a·n
// is a·n exactly); the other rules sample at p · freq (no shift). One call site thus computes any of
// them with the snippets' own operations: the graph interpreter calls it for each such instruction,
// the generated programs in a loop over a batch of such nodes (core/glsl_generator.cpp, "Perlin
// batches"), so a graph of many noise nodes gives the driver one noise body, not one per node. The
// parameters a rule does not use are ignored (octaves, lacunarity and gain for noise; the ridge
// offset but for the ridged multifractal; the shift but for noise).
const int RELEVO_PERLIN_FBM = 0;
const int RELEVO_PERLIN_TURBULENCE = 1;
const int RELEVO_PERLIN_RIDGED = 2;
const int RELEVO_PERLIN_NOISE = 3;
float relevo_perlinFractal(int rule, vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain,
                           float ridgeOffset, vec3 offset) {
    bool single = rule == RELEVO_PERLIN_NOISE;
    int count = single ? 1 : octaves;
    vec3 shift = single ? offset : vec3(0.0);
    RelevoOctaves s = relevo_octavesBegin(frequency, amplitude);
    for (int i = 0; i < RELEVO_MAX_OCTAVES; ++i) {
        if (i >= count) break;
        float n = relevo_noise(p * s.freq + shift);
        if (rule == RELEVO_PERLIN_TURBULENCE) relevo_turbulenceAdd(n, s);
        else if (rule == RELEVO_PERLIN_RIDGED) relevo_ridgedAdd(n, ridgeOffset, s);
        else relevo_fbmAdd(n, s);
        relevo_octaveAdvance(s, lacunarity, gain);
    }
    return s.sum;
}
vec3 relevo_perlinFractalJet(int rule, mat3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain,
                             float ridgeOffset, vec3 offset) {
    bool single = rule == RELEVO_PERLIN_NOISE;
    int count = single ? 1 : octaves;
    vec3 shift = single ? offset : vec3(0.0);
    RelevoOctaveJets s = relevo_octaveJetsBegin(frequency, amplitude);
    for (int i = 0; i < RELEVO_MAX_OCTAVES; ++i) {
        if (i >= count) break;
        vec3 gradient;
        float value = relevo_noiseGradient(p[0] * s.freq + shift, gradient);
        vec3 n = vec3(value, s.freq * dot(gradient, p[1]), s.freq * dot(gradient, p[2]));  // relevo_noiseJet, shifted
        if (rule == RELEVO_PERLIN_TURBULENCE) relevo_turbulenceAdd(n, s);
        else if (rule == RELEVO_PERLIN_RIDGED) relevo_ridgedAdd(n, ridgeOffset, s);
        else relevo_fbmAdd(n, s);
        relevo_octaveAdvance(s, lacunarity, gain);
    }
    return s.sum;
}
