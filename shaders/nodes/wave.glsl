// Node 'wave': Blender's Wave Texture without distortion (C++ twin: core/nodes/pattern_nodes.cpp).
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// Written once on float jets (lib/alu.glsl); the value functions run them with zero derivatives.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
vec3 relevo_waveJet(mat3 vector, int waveType, int bands, int rings, int profile, float scale, float phase) {
    vec3 x = relevo_jetAt(vector, 0) * scale, y = relevo_jetAt(vector, 1) * scale, z = relevo_jetAt(vector, 2) * scale;
    vec3 n;
    if (waveType == 0) {
        n = bands == 0 ? x * 20.0 : bands == 1 ? y * 20.0 : bands == 2 ? z * 20.0 : (x + y + z) * 10.0;
    } else {
        vec3 xx = relevo_jetMul(x, x), yy = relevo_jetMul(y, y), zz = relevo_jetMul(z, z);
        vec3 r2 = rings == 0 ? yy + zz : rings == 1 ? xx + zz : rings == 2 ? xx + yy : xx + yy + zz;
        n = relevo_jetSqrt(r2) * 20.0;
    }
    n += vec3(phase, 0.0, 0.0);
    if (profile == 0) return vec3(0.5, 0.0, 0.0) + 0.5 * relevo_jetSin(n - vec3(0.5 * RELEVO_ALU_PI, 0.0, 0.0));
    vec3 m = n / (2.0 * RELEVO_ALU_PI);
    if (profile == 1) return m - relevo_jetFloor(m);
    return relevo_jetAbs(m - relevo_jetFloor(m + vec3(0.5, 0.0, 0.0))) * 2.0;
}
void node_wave_jet(mat3 vector, int wave_type, int bands_direction, int rings_direction, int wave_profile, float scale,
                   float phase_offset, out vec3 fac) {
    fac = relevo_waveJet(vector, wave_type, bands_direction, rings_direction, wave_profile, scale, phase_offset);
}
void node_wave(vec3 vector, int wave_type, int bands_direction, int rings_direction, int wave_profile, float scale,
               float phase_offset, out float fac) {
    fac = relevo_waveJet(relevo_jetConstant(vector), wave_type, bands_direction, rings_direction, wave_profile, scale, phase_offset).x;
}
