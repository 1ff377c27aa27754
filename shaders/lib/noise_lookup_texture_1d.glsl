// Noise lookup "texture_1d": Perlin's permutation as a 256-texel GL_R32I 1D texture read with
// texelFetch (app/render/noise_tables.*, bound by the renderer on its reserved unit). Same 14 lookups
// as const_array, but served by the texture cache instead of one local-memory address at a time.
// The binding must match kNoisePermutationUnit in app/render/noise_tables.h.

layout(binding = 32) uniform isampler1D relevo_noisePermutation;

int relevo_perm(int i) { return texelFetch(relevo_noisePermutation, i & 255, 0).r; }

#pragma relevo include "lib/noise_hash_chain.glsl"
