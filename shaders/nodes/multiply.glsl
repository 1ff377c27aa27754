// Node 'multiply': a · b
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_multiply(float a, float b, out float result) { result = a * b; }
void node_multiply(vec2 a, vec2 b, out vec2 result) { result = a * b; }
void node_multiply(vec3 a, vec3 b, out vec3 result) { result = a * b; }
