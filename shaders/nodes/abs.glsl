// Node 'abs': |x|
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_abs(float x, out float result) { result = abs(x); }
void node_abs(vec2 x, out vec2 result) { result = abs(x); }
void node_abs(vec3 x, out vec3 result) { result = abs(x); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_abs_jet(vec3 x, out vec3 result) { result = relevo_jetChain(x, abs(x.x), sign(x.x)); }
void node_abs_jet(mat3x2 x, out mat3x2 result) { result = relevo_jetChain(x, abs(x[0]), sign(x[0])); }
void node_abs_jet(mat3 x, out mat3 result) { result = relevo_jetChain(x, abs(x[0]), sign(x[0])); }
