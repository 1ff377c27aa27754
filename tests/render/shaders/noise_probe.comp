#version 450 core
// The noise library alone at points, for tests/render/noise_lookup_test.cpp. The test inserts
// "#define RELEVO_PROBE_GRADIENT" after the #version line to probe relevo_noiseGradient instead of
// relevo_noise: two programs, so no compiler can share the value between the two functions.
#pragma relevo include "lib/noise.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };   // xyz: where
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; }; // x: value, yzw: gradient
uniform int u_pointCount;

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_pointCount) return;
#ifdef RELEVO_PROBE_GRADIENT
    vec3 gradient;
    float value = relevo_noiseGradient(points[i].xyz, gradient);
    results[i] = vec4(value, gradient);
#else
    results[i] = vec4(relevo_noise(points[i].xyz), 0.0, 0.0, 0.0);
#endif
}
