// Integer-lattice hashes from Perlin's permutation (core/perlin.h), shared by the value, simplex and
// Voronoi noises so that the CPU reference and the GLSL (shaders/lib/lattice_hash.glsl) pick the same
// integers: every hash is P[i & 255] of sums of small integers, exact on both sides.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/perlin.h"

namespace relevo::lattice {

// P[i & 255] (two's-complement &, as GLSL's relevo_perm).
inline int perm(int i) { return perlinPermutation()[static_cast<std::size_t>(i & 255)]; }

// floor(x) & 255 without converting an out-of-range double to int (as core/perlin.cpp's cells): the
// wrap is done in floating point, where it is exact; a non-finite coordinate gives cell 0.
inline int wrap(double floored) { return std::isfinite(floored) ? static_cast<int>(std::fmod(floored, 256.0)) & 255 : 0; }

// Perlin's chain P[P[P[x] + y] + z] (and P[P[x] + y] in 2D), each step masked.
inline int hash3(int x, int y, int z) { return perm(perm(perm(x) + y) + z); }
inline int hash2(int x, int y) { return perm(perm(x) + y); }

// A fixed 32-bit integer mixer (Wellons' lowbias32), exact in GLSL's uint arithmetic too: spreads a
// table hash over 32 bits, so a cell's feature point and colour need no further table lookups (each
// lookup is a texture fetch the driver compiles anew at every call site).
inline std::uint32_t mix32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

}  // namespace relevo::lattice
