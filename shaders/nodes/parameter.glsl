// Node 'parameter': an exposed parameter (min and max bound the editor, not the shader)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_parameter(float value, float min_, float max_, out float out_) { out_ = value; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_parameter_jet(float value, float min_, float max_, out vec3 out_) { out_ = relevo_jetConstant(value); }
