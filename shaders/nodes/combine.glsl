// Node 'combine': a vec3 from three numbers
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_combine(float x, float y, float z, out vec3 result) { result = vec3(x, y, z); }
