// Node 'output': the material output; the generator reads its inputs directly, this exists for probes
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_output(float displacement, vec3 base_color) {}
