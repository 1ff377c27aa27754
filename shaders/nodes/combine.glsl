// Node 'combine': a vec3 from three numbers
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_combine(float x, float y, float z, out vec3 result) { result = vec3(x, y, z); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_combine_jet(vec3 x, vec3 y, vec3 z, out mat3 result) { result = transpose(mat3(x, y, z)); }
