// Node 'constant': a constant number (a uniform, so editing it never recompiles)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_constant(float value, out float result) { result = value; }
