// Node 'min': min(a, b)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_min(float a, float b, out float result) { result = min(a, b); }
void node_min(vec2 a, vec2 b, out vec2 result) { result = min(a, b); }
void node_min(vec3 a, vec3 b, out vec3 result) { result = min(a, b); }
