#version 450 core
// The preview's ground grid: one square of half-side u_extent at height u_height under the object
// (object space, z up), drawn as a 4-vertex triangle strip without vertex buffers.
uniform mat4 u_viewProjection;
uniform float u_extent;
uniform float u_height;
out vec2 v_ground;

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
    v_ground = corner * u_extent;
    gl_Position = u_viewProjection * vec4(v_ground, u_height, 1.0);
}
