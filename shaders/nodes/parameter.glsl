// Node 'parameter': an exposed parameter (min and max bound the editor, not the shader)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_parameter(float value, float lo, float hi, out float result) { result = value; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_parameter_jet(float value, float lo, float hi, out vec3 result) { result = relevo_jetConstant(value); }
