// Node 'max': max(a, b)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_max(float a, float b, out float result) { result = max(a, b); }
void node_max(vec2 a, vec2 b, out vec2 result) { result = max(a, b); }
void node_max(vec3 a, vec3 b, out vec3 result) { result = max(a, b); }
