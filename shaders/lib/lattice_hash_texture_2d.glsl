// Lattice hashes for the noise lookup "texture_2d" (lib/noise_lookup_texture_2d.glsl): P[i & 255] is
// the first of row 256's hash pair, and P[P[x] + y] the red channel of texel (x, y), so a 3D hash is
// two fetches and a 2D one a single fetch.
int relevo_perm(int i) { return relevo_noiseHashPair(i).x; }
int relevo_hash2(ivec2 c) { return int(texelFetch(relevo_noiseTable, c & 255, 0).r); }
int relevo_hash3(ivec3 c) { return relevo_perm(relevo_hash2(c.xy) + c.z); }
