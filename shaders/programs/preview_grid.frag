#version 450 core
// Grid lines every u_spacing object units and a stronger one every fourth, about a pixel wide at any
// distance (their width follows the screen-space derivative), fading out towards the square's edge.
uniform float u_spacing;
uniform float u_extent;
in vec2 v_ground;
out vec4 fragColor;

float lines(vec2 p, float spacing) {
    vec2 g = p / spacing;
    vec2 d = abs(fract(g - 0.5) - 0.5) / max(fwidth(g), vec2(1e-6));
    return 1.0 - min(min(d.x, d.y), 1.0);
}

void main() {
    float fade = 1.0 - smoothstep(0.5, 1.0, length(v_ground) / u_extent);
    float a = max(0.3 * lines(v_ground, u_spacing), 0.6 * lines(v_ground, 4.0 * u_spacing)) * fade;
    fragColor = vec4(0.55, 0.57, 0.62, a);
}
