// Writes uColor, used to check uniform setting.
#version 450 core

uniform vec4 uColor;
out vec4 fragColor;

void main() {
    fragColor = uColor;
}
