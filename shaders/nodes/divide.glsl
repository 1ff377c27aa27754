// Node 'divide': a / b
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_divide(float a, float b, out float result) { result = a / b; }
void node_divide(vec2 a, vec2 b, out vec2 result) { result = a / b; }
void node_divide(vec3 a, vec3 b, out vec3 result) { result = a / b; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_divide_jet(vec3 a, vec3 b, out vec3 result) { result = relevo_jetDiv(a, b); }
void node_divide_jet(mat3x2 a, mat3x2 b, out mat3x2 result) { result = relevo_jetDiv(a, b); }
void node_divide_jet(mat3 a, mat3 b, out mat3 result) { result = relevo_jetDiv(a, b); }
