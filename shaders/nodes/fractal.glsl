// Node 'fractal': Σ amplitude·gainⁱ · basis(frequency·lacunarityⁱ · p), basis 0 simplex, 1 value, 2 Voronoi F1
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// A fractal node's snippet is its octave protocol (core/glsl_generator.cpp, "octave groups"), as nodes/fbm.glsl.
#pragma relevo include "lib/fractal.glsl"
#pragma relevo include "lib/simplex_noise.glsl"
#pragma relevo include "lib/value_noise.glsl"
#pragma relevo include "lib/voronoi.glsl"

// One octave's basis at q = p · freq, with its gradient in q. The Voronoi basis' cell loop takes its
// pass count from the octave count (1 for any valid one): a trip count the compiler cannot fold keeps
// it a loop — Mesa unrolls a constant 27-iteration loop, eight times over in a graph of eight.
float relevo_fractalBasis(vec3 q, int basis, int octaves, out vec3 gradient) {
    if (basis == 0) return relevo_simplex3(q, gradient);
    if (basis == 1) return relevo_valueNoiseGradient(q, gradient);
    return relevo_voronoiF1(q, 1.0, basis == 2 && octaves > 0 ? 27 : 0, gradient);
}

void node_fractal_begin(float frequency, float amplitude, int octaves, float lacunarity, float gain, int basis, out RelevoOctaves s) { s = relevo_octavesBegin(frequency, amplitude); }
void node_fractal_octave(int i, vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain, int basis, inout RelevoOctaves s) {
    if (i >= octaves) return;
    vec3 gradient;
    relevo_fbmAdd(relevo_fractalBasis(p * s.freq, basis, octaves, gradient), s);
    relevo_octaveAdvance(s, lacunarity, gain);
}
void node_fractal_end(RelevoOctaves s, out float out_) { out_ = s.sum; }

void node_fractal_begin_jet(float frequency, float amplitude, int octaves, float lacunarity, float gain, int basis, out RelevoOctaveJets s) { s = relevo_octaveJetsBegin(frequency, amplitude); }
void node_fractal_octave_jet(int i, mat3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain, int basis, inout RelevoOctaveJets s) {
    if (i >= octaves) return;
    vec3 gradient;
    float n = relevo_fractalBasis(p[0] * s.freq, basis, octaves, gradient);
    relevo_fbmAdd(vec3(n, s.freq * dot(gradient, p[1]), s.freq * dot(gradient, p[2])), s);
    relevo_octaveAdvance(s, lacunarity, gain);
}
void node_fractal_end_jet(RelevoOctaveJets s, out vec3 out_) { out_ = s.sum; }
