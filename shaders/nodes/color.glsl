// Node 'color': a constant colour
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_color(vec3 value, out vec3 result) { result = value; }
