// Node 'fbm': Σ amplitude·gainⁱ · noise(frequency·lacunarityⁱ · p)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// A fractal node's snippet is its octave protocol (core/glsl_generator.cpp, "octave groups"):
// _begin sets the state up from the parameters, _octave adds octave i (nothing past the node's own
// octave count), _end reads the result; each in value and jet form.
#pragma relevo include "lib/fractal.glsl"

void node_fbm_begin(float frequency, float amplitude, int octaves, float lacunarity, float gain, out RelevoOctaves s) { s = relevo_octavesBegin(frequency, amplitude); }
void node_fbm_octave(int i, vec3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain, inout RelevoOctaves s) {
    if (i >= octaves) return;
    relevo_fbmOctave(p, s);
    relevo_octaveAdvance(s, lacunarity, gain);
}
void node_fbm_end(RelevoOctaves s, out float out_) { out_ = s.sum; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_fbm_begin_jet(float frequency, float amplitude, int octaves, float lacunarity, float gain, out RelevoOctaveJets s) { s = relevo_octaveJetsBegin(frequency, amplitude); }
void node_fbm_octave_jet(int i, mat3 p, float frequency, float amplitude, int octaves, float lacunarity, float gain, inout RelevoOctaveJets s) {
    if (i >= octaves) return;
    relevo_fbmOctave(p, s);
    relevo_octaveAdvance(s, lacunarity, gain);
}
void node_fbm_end_jet(RelevoOctaveJets s, out vec3 out_) { out_ = s.sum; }
