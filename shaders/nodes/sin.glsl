// Node 'sin': sin(x)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_sin(float x, out float result) { result = sin(x); }
void node_sin(vec2 x, out vec2 result) { result = sin(x); }
void node_sin(vec3 x, out vec3 result) { result = sin(x); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_sin_jet(vec3 x, out vec3 result) { result = relevo_jetChain(x, sin(x.x), cos(x.x)); }
void node_sin_jet(mat3x2 x, out mat3x2 result) { result = relevo_jetChain(x, sin(x[0]), cos(x[0])); }
void node_sin_jet(mat3 x, out mat3 result) { result = relevo_jetChain(x, sin(x[0]), cos(x[0])); }
