// Node 'constant': a constant number (a uniform, so editing it never recompiles)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_constant(float value, out float result) { result = value; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_constant_jet(float value, out vec3 result) { result = relevo_jetConstant(value); }
