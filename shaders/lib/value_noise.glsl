// Value noise, as core/value_noise.cpp: lattice values P[corner hash] / 127.5 − 1 at the 8 corners
// of the cell (the same corner hashes as Perlin's noise, relevo_noiseHashes), blended with the
// quintic fade; with its analytic gradient.
#pragma relevo include "lib/noise.glsl"

float relevo_valueNoiseGradient(vec3 p, out vec3 gradient) {
    vec3 cell = floor(p);
    int X = int(cell.x) & 255, Y = int(cell.y) & 255, Z = int(cell.z) & 255;
    vec3 f = p - cell;
    ivec4 low, high;  // corners (0,0,0), (1,0,0), (0,1,0), (1,1,0), and the same at z + 1
    relevo_noiseHashes(ivec3(X, Y, Z), low, high);
    vec4 a = vec4(low) / 127.5 - 1.0, b = vec4(high) / 127.5 - 1.0;
    vec3 w = vec3(relevo_fade(f.x), relevo_fade(f.y), relevo_fade(f.z)), dw = relevo_fadeDerivative(f);
    // Blend along x (the pairs (000, 100), (010, 110), (001, 101), (011, 111)), then y, then z.
    vec4 x0 = vec4(a.x, a.z, b.x, b.z), x1 = vec4(a.y, a.w, b.y, b.w);
    vec4 vx = mix(x0, x1, w.x);
    vec2 vy = mix(vx.xz, vx.yw, w.y);
    vec4 ex = x1 - x0;
    vec2 ey = mix(ex.xz, ex.yw, w.y);
    gradient = vec3(dw.x * mix(ey.x, ey.y, w.z), dw.y * mix(vx.y - vx.x, vx.w - vx.z, w.z), dw.z * (vy.y - vy.x));
    return mix(vy.x, vy.y, w.z);
}
float relevo_valueNoise(vec3 p) {
    vec3 gradient;
    return relevo_valueNoiseGradient(p, gradient);
}
