// A trivial compute shader, to check that compute-only programs link.
#version 450 core

layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { uint value; };

void main() {
    value = 42u;
}
