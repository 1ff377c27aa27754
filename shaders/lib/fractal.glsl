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
