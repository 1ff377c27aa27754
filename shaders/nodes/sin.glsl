// Node 'sin': sin(x)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_sin(float x, out float result) { result = sin(x); }
void node_sin(vec2 x, out vec2 result) { result = sin(x); }
void node_sin(vec3 x, out vec3 result) { result = sin(x); }
