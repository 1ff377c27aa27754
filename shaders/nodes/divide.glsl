// Node 'divide': a / b
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_divide(float a, float b, out float result) { result = a / b; }
void node_divide(vec2 a, vec2 b, out vec2 result) { result = a / b; }
void node_divide(vec3 a, vec3 b, out vec3 result) { result = a / b; }
