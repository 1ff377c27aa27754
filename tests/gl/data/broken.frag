// Deliberately invalid: an undeclared identifier and a missing semicolon.
#version 450 core

out vec4 fragColor;

void main() {
    fragColor = vec4(undeclaredThing, 0.0, 1.0)
}
