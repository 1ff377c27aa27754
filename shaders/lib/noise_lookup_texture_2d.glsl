// Noise lookup "texture_2d" (GPU Gems 2, ch. 26): one 256 × 257 GL_RGBA8UI texture
// (app/render/noise_tables.*, bound by the renderer on its reserved unit) replaces the 14 dependent
// lookups by 5 in two rounds:
//   rows 0..255, texel (X, Y): P[P[X] + Y], P[P[X] + Y + 1], P[P[X + 1] + Y], P[P[X + 1] + Y + 1]
//                              (Perlin's AA, AB, BA, BB before "+ Z"; indices & 255);
//   row 256, texel i:          P[i], P[(i + 1) & 255] (a corner's hash and the one at z + 1).
// Integer texels, so every hash is exactly Perlin's and the noise values stay float for float.
// The binding must match kNoiseTableUnit in app/render/noise_tables.h.

layout(binding = 33) uniform usampler2D relevo_noiseTable;

const int RELEVO_NOISE_PAIR_ROW = 256;

ivec2 relevo_noiseHashPair(int i) { return ivec2(texelFetch(relevo_noiseTable, ivec2(i & 255, RELEVO_NOISE_PAIR_ROW), 0).rg); }

// The hashes of a cell's 8 corners: low = corners (0,0,0), (1,0,0), (0,1,0), (1,1,0) (Perlin's AA, BA,
// AB, BB), high = the same corners at z + 1. cell is floor(p) & 255.
void relevo_noiseHashes(ivec3 cell, out ivec4 low, out ivec4 high) {
    ivec4 corner = ivec4(texelFetch(relevo_noiseTable, cell.xy, 0)) + cell.z;  // AA, AB, BA, BB
    ivec2 aa = relevo_noiseHashPair(corner.x), ab = relevo_noiseHashPair(corner.y);
    ivec2 ba = relevo_noiseHashPair(corner.z), bb = relevo_noiseHashPair(corner.w);
    low = ivec4(aa.x, ba.x, ab.x, bb.x);
    high = ivec4(aa.y, ba.y, ab.y, bb.y);
}
