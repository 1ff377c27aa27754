#version 450 core
// Sets the patch's tessellation levels once per patch (as in the thesis), clamped to what the GPU allows.
layout(vertices = 4) out;

flat in int vInstance[];
patch out int tcInstance;

uniform float u_tessInner;
uniform float u_tessOuter;
uniform float u_maxTessLevel;  // GL_MAX_TESS_GEN_LEVEL

void main() {
    if (gl_InvocationID == 0) {
        float inner = clamp(u_tessInner, 1.0, u_maxTessLevel);
        float outer = clamp(u_tessOuter, 1.0, u_maxTessLevel);
        gl_TessLevelInner[0] = inner;
        gl_TessLevelInner[1] = inner;
        gl_TessLevelOuter[0] = outer;
        gl_TessLevelOuter[1] = outer;
        gl_TessLevelOuter[2] = outer;
        gl_TessLevelOuter[3] = outer;
        tcInstance = vInstance[0];
    }
}
