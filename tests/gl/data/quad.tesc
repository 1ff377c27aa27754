// Passes the quad patch through and sets every inner and outer level to uLevel.
#version 450 core

layout(vertices = 4) out;

uniform float uLevel;

void main() {
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    if (gl_InvocationID == 0) {
        gl_TessLevelOuter[0] = uLevel;
        gl_TessLevelOuter[1] = uLevel;
        gl_TessLevelOuter[2] = uLevel;
        gl_TessLevelOuter[3] = uLevel;
        gl_TessLevelInner[0] = uLevel;
        gl_TessLevelInner[1] = uLevel;
    }
}
