#version 450 core
// The editor's difference view of the tessellated and POM previews (drawn with fullscreen.vert):
// red where only the tessellated variant covers a pixel, blue where only POM does, and where both
// do a heat map (black → yellow → white) of the difference of their linear depths.
out vec4 fragColor;
uniform sampler2D u_depthTess;  // window-space depth, 1 where nothing was drawn
uniform sampler2D u_depthPom;
uniform vec2 u_nearFar;         // the camera's clip planes
uniform float u_depthRange;     // linear depth difference shown as full heat

float linearDepth(float d) {
    float z = d * 2.0 - 1.0;
    return 2.0 * u_nearFar.x * u_nearFar.y / (u_nearFar.y + u_nearFar.x - z * (u_nearFar.y - u_nearFar.x));
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float a = texelFetch(u_depthTess, p, 0).r, b = texelFetch(u_depthPom, p, 0).r;
    bool ca = a < 1.0, cb = b < 1.0;
    if (ca && !cb) fragColor = vec4(1.0, 0.1, 0.1, 1.0);
    else if (cb && !ca) fragColor = vec4(0.15, 0.35, 1.0, 1.0);
    else if (!ca && !cb) fragColor = vec4(0.09, 0.09, 0.11, 1.0);
    else {
        float t = clamp(abs(linearDepth(a) - linearDepth(b)) / u_depthRange, 0.0, 1.0);
        fragColor = vec4(clamp(t * 3.0, 0.0, 1.0), clamp(t * 3.0 - 1.0, 0.0, 1.0), clamp(t * 3.0 - 2.0, 0.0, 1.0), 1.0);
    }
}
