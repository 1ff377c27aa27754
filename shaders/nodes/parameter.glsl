// Node 'parameter': an exposed parameter (min and max bound the editor, not the shader)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_parameter(float value, float lo, float hi, out float result) { result = value; }
