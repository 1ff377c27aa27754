// Node 'mix': a · (1 − t) + b · t
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_mix(float a, float b, float t, out float result) { result = a * (1.0 - t) + b * t; }
void node_mix(vec2 a, vec2 b, vec2 t, out vec2 result) { result = a * (1.0 - t) + b * t; }
void node_mix(vec3 a, vec3 b, vec3 t, out vec3 result) { result = a * (1.0 - t) + b * t; }
