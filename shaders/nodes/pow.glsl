// Node 'pow': max(x, 0) ^ exponent (GLSL leaves negative bases undefined)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_pow(float x, float exponent, out float result) { result = pow(max(x, 0.0), exponent); }
void node_pow(vec2 x, float exponent, out vec2 result) { result = pow(max(x, 0.0), vec2(exponent)); }
void node_pow(vec3 x, float exponent, out vec3 result) { result = pow(max(x, 0.0), vec3(exponent)); }
