#version 450 core
// Evaluates the material (relevo_probe: the displacement, or a probed node's output) at points.
#pragma relevo material

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };       // xyz: object-space position
layout(std430, binding = 1) readonly buffer Extras { vec4 extras[]; };       // xy: uv
layout(std430, binding = 2) readonly buffer Normals { vec4 normals[]; };     // xyz: unit normal
layout(std430, binding = 3) writeonly buffer Results { vec4 results[]; };    // xyz: value, padded with 0
layout(std430, binding = 4) writeonly buffer Derivatives { vec4 derivatives[]; };  // 2 per point
uniform int u_pointCount;
// With u_jets = 1 the probe's derivatives along two tangents are written too: how the position, uv
// and normal move along each (the same for every point; partial derivatives take unit seeds).
uniform int u_jets;
uniform vec3 u_seedPosition[2];
uniform vec2 u_seedUv[2];
uniform vec3 u_seedNormal[2];

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_pointCount) return;
    if (u_jets == 0) {
        results[i] = vec4(relevo_probe(points[i].xyz, extras[i].xy, normals[i].xyz), 0.0);
        return;
    }
    mat3 jet = relevo_probeJet(mat3(points[i].xyz, u_seedPosition[0], u_seedPosition[1]),
                               mat3x2(extras[i].xy, u_seedUv[0], u_seedUv[1]),
                               mat3(normals[i].xyz, u_seedNormal[0], u_seedNormal[1]));
    results[i] = vec4(jet[0], 0.0);
    derivatives[2 * i] = vec4(jet[1], 0.0);
    derivatives[2 * i + 1] = vec4(jet[2], 0.0);
}
