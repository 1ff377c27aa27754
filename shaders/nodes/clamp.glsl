// Node 'clamp': min(max(x, lo), hi)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_clamp(float x, float lo, float hi, out float result) { result = min(max(x, lo), hi); }
void node_clamp(vec2 x, float lo, float hi, out vec2 result) { result = min(max(x, lo), hi); }
void node_clamp(vec3 x, float lo, float hi, out vec3 result) { result = min(max(x, lo), hi); }
