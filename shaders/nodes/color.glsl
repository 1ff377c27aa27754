// Node 'color': a constant colour
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_color(vec3 value, out vec3 result) { result = value; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_color_jet(vec3 value, out mat3 result) { result = relevo_jetConstant(value); }
