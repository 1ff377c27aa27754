// Places each generated vertex bilinearly on the quad (corners 0,1,2,3 counter-clockwise) and forwards its tess coordinate.
#version 450 core

layout(quads, equal_spacing, ccw) in;

out vec2 vCoord;

void main() {
    vec2 uv = gl_TessCoord.xy;
    vec4 bottom = mix(gl_in[0].gl_Position, gl_in[1].gl_Position, uv.x);
    vec4 top = mix(gl_in[3].gl_Position, gl_in[2].gl_Position, uv.x);
    gl_Position = mix(bottom, top, uv.y);
    vCoord = uv;
}
