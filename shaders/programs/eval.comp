#version 450 core
// Evaluates the material (relevo_probe: the displacement, or a probed node's output) at points.
#pragma relevo material

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };       // xyz: object-space position
layout(std430, binding = 1) readonly buffer Extras { vec4 extras[]; };       // xy: uv
layout(std430, binding = 2) readonly buffer Normals { vec4 normals[]; };     // xyz: unit normal
layout(std430, binding = 3) writeonly buffer Results { vec4 results[]; };    // xyz: value, padded with 0
uniform int u_pointCount;

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_pointCount) return;
    results[i] = vec4(relevo_probe(points[i].xyz, extras[i].xy, normals[i].xyz), 0.0);
}
