// Node 'abs': |x|
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_abs(float x, out float result) { result = abs(x); }
void node_abs(vec2 x, out vec2 result) { result = abs(x); }
void node_abs(vec3 x, out vec3 result) { result = abs(x); }
