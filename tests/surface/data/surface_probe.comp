// Probe for shaders/lib/surface.glsl: evaluates the frame at each uv of the input buffer.
// Assembled at run time as version.glsl + shaders/lib/surface.glsl + this file.
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer relevo_ProbeInput { vec2 relevo_probeUv[]; };
// Six vec4 per sample: position, du, dv, normal, normalDu, normalDv (w unused).
layout(std430, binding = 1) writeonly buffer relevo_ProbeOutput { vec4 relevo_probeOut[]; };

uniform uint u_probeCount;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_probeCount) return;
    vec2 uv = relevo_probeUv[i];
    vec3 position, du, dv, normal, normalDu, normalDv;
    relevo_surface(uv, position, du, dv, normal);
    relevo_surfaceNormalDerivatives(uv, normalDu, normalDv);
    relevo_probeOut[6u * i + 0u] = vec4(position, 0.0);
    relevo_probeOut[6u * i + 1u] = vec4(du, 0.0);
    relevo_probeOut[6u * i + 2u] = vec4(dv, 0.0);
    relevo_probeOut[6u * i + 3u] = vec4(normal, 0.0);
    relevo_probeOut[6u * i + 4u] = vec4(normalDu, 0.0);
    relevo_probeOut[6u * i + 5u] = vec4(normalDv, 0.0);
}
