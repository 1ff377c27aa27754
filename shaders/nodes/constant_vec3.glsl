// Node 'constant_vec3': a constant vector
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_constant_vec3(vec3 value, out vec3 result) { result = value; }
