// Node 'uv': the surface parameter (u, v)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_uv(vec3 posObject, vec2 uv, vec3 normalObject, out vec2 result) { result = uv; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_uv_jet(mat3 posObject, mat3x2 uv, mat3 normalObject, out mat3x2 result) { result = uv; }
