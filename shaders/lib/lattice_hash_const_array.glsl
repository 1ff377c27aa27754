// Lattice hashes for the noise lookup "const_array": its relevo_perm (lib/noise_lookup_const_array.glsl) serves them.
// P[P[P[x] + y] + z] and P[P[x] + y] by the chain of single lookups (relevo_perm masks its argument).
int relevo_hash3(ivec3 c) { return relevo_perm(relevo_perm(relevo_perm(c.x) + c.y) + c.z); }
int relevo_hash2(ivec2 c) { return relevo_perm(relevo_perm(c.x) + c.y); }
