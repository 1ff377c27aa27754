// Integer-lattice hashes from Perlin's permutation, as core/lattice_hash.h: P[i & 255] of sums of
// small integers, so the CPU reference and the GPU pick the same integers. relevo_perm comes from the
// program's noise lookup (lib/noise_lookup_<variant>.glsl); `#pragma relevo lattice_hash` adds the
// hashes for that variant (lib/lattice_hash_<variant>.glsl), and relevo_perm where it has none.
#pragma relevo include "lib/noise.glsl"
#pragma relevo lattice_hash

// The variant file defines relevo_hash3(ivec3 c) = P[P[P[x] + y] + z] and relevo_hash2(ivec2 c) =
// P[P[x] + y], each step masked, with as few fetches as its tables allow.
