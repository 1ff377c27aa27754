#version 450 core
// The preview's background: the environment map seen through each pixel (lib/environment.glsl's
// mapping), drawn with programs/fullscreen.vert before the object.
#pragma relevo include "lib/environment.glsl"
uniform mat4 u_inverseViewProjection;  // GL clip space to world space
uniform vec2 u_viewportSize;           // pixels
out vec4 fragColor;

void main() {
    vec2 ndc = gl_FragCoord.xy / u_viewportSize * 2.0 - 1.0;
    vec4 near = u_inverseViewProjection * vec4(ndc, -1.0, 1.0);
    vec4 far = u_inverseViewProjection * vec4(ndc, 1.0, 1.0);
    vec3 d = normalize(far.xyz / far.w - near.xyz / near.w);
    fragColor = vec4(u_environmentStrength * textureLod(u_environmentMap, relevo_environmentUv(relevo_environmentFrame(d)), 0.0).rgb, 1.0);
}
