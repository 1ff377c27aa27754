// Node 'output': the material output; the generator reads its inputs directly, this exists for probes
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_output(float displacement, vec3 base_color) {}

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_output_jet(vec3 displacement, mat3 base_color) {}
