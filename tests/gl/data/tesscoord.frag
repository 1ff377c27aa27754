// Colours each pixel with the interpolated tess coordinate: red = u, green = v.
#version 450 core

in vec2 vCoord;
out vec4 fragColor;

void main() {
    fragColor = vec4(vCoord, 0.0, 1.0);
}
