#include "core/value_noise.h"

#include <cmath>

#include "core/lattice_hash.h"

namespace relevo {
namespace {
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double fadeDerivative(double t) { return 30 * t * t * (t * (t - 2) + 1); }
double latticeValue(int hash) { return hash / 127.5 - 1.0; }
}  // namespace

double valueNoiseLattice(int x, int y, int z) { return latticeValue(lattice::hash3(x & 255, y & 255, z & 255)); }

NoiseSample valueNoise(double x, double y, double z) {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const int X = lattice::wrap(fx), Y = lattice::wrap(fy), Z = lattice::wrap(fz);
    const double f[3] = {x - fx, y - fy, z - fz};
    // Perlin's chain (AA, BA, AB, BB and the same at z + 1), as shaders/lib/noise_hash_chain.glsl.
    const int A = lattice::perm(X) + Y, B = lattice::perm(X + 1) + Y;
    const int AA = lattice::perm(A) + Z, AB = lattice::perm(A + 1) + Z, BA = lattice::perm(B) + Z, BB = lattice::perm(B + 1) + Z;
    const int hashes[8] = {lattice::perm(AA),     lattice::perm(BA),     lattice::perm(AB),     lattice::perm(BB),
                           lattice::perm(AA + 1), lattice::perm(BA + 1), lattice::perm(AB + 1), lattice::perm(BB + 1)};
    const double w1[3] = {fade(f[0]), fade(f[1]), fade(f[2])};
    const double d1[3] = {fadeDerivative(f[0]), fadeDerivative(f[1]), fadeDerivative(f[2])};
    NoiseSample s;
    // The same blend order as the GLSL's mix(mix(mix(...))): x, then y, then z.
    double vx[4];
    for (int i = 0; i < 4; ++i) {
        const double a = latticeValue(hashes[2 * i]), b = latticeValue(hashes[2 * i + 1]);
        vx[i] = a + w1[0] * (b - a);
    }
    const double vy0 = vx[0] + w1[1] * (vx[1] - vx[0]), vy1 = vx[2] + w1[1] * (vx[3] - vx[2]);
    s.value = vy0 + w1[2] * (vy1 - vy0);
    for (int corner = 0; corner < 8; ++corner) {
        const int ix = corner & 1, iy = (corner >> 1) & 1, iz = (corner >> 2) & 1;
        const double v = latticeValue(hashes[corner]);
        const double wx = ix ? w1[0] : 1 - w1[0], wy = iy ? w1[1] : 1 - w1[1], wz = iz ? w1[2] : 1 - w1[2];
        const double dwx = ix ? d1[0] : -d1[0], dwy = iy ? d1[1] : -d1[1], dwz = iz ? d1[2] : -d1[2];
        s.gradient[0] += dwx * wy * wz * v;
        s.gradient[1] += wx * dwy * wz * v;
        s.gradient[2] += wx * wy * dwz * v;
    }
    return s;
}

}  // namespace relevo
