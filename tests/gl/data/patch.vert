// Emits the four corners of a full-screen quad patch from the vertex index, so no vertex buffer is needed.
#version 450 core

void main() {
    const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));
    gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}
