// Perlin's hash chain from a single-entry permutation lookup relevo_perm(i) (= P[i & 255]), as in
// ImprovedNoise.java: 14 lookups in three dependent rounds. Shared by the variants that only change
// where relevo_perm reads from (const_array, texture_1d).

// The hashes of a cell's 8 corners: low = corners (0,0,0), (1,0,0), (0,1,0), (1,1,0) (Perlin's AA, BA,
// AB, BB), high = the same corners at z + 1 (AA + 1, BA + 1, AB + 1, BB + 1). cell is floor(p) & 255.
void relevo_noiseHashes(ivec3 cell, out ivec4 low, out ivec4 high) {
    int A = relevo_perm(cell.x) + cell.y, AA = relevo_perm(A) + cell.z, AB = relevo_perm(A + 1) + cell.z;
    int B = relevo_perm(cell.x + 1) + cell.y, BA = relevo_perm(B) + cell.z, BB = relevo_perm(B + 1) + cell.z;
    low = ivec4(relevo_perm(AA), relevo_perm(BA), relevo_perm(AB), relevo_perm(BB));
    high = ivec4(relevo_perm(AA + 1), relevo_perm(BA + 1), relevo_perm(AB + 1), relevo_perm(BB + 1));
}
