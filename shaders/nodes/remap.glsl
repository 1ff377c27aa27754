// Node 'remap': [inMin, inMax] → [outMin, outMax], unclamped
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_remap(float x, float inMin, float inMax, float outMin, float outMax, out float result) { result = outMin + (x - inMin) * (outMax - outMin) / (inMax - inMin); }
void node_remap(vec2 x, float inMin, float inMax, float outMin, float outMax, out vec2 result) { result = outMin + (x - inMin) * (outMax - outMin) / (inMax - inMin); }
void node_remap(vec3 x, float inMin, float inMax, float outMin, float outMax, out vec3 result) { result = outMin + (x - inMin) * (outMax - outMin) / (inMax - inMin); }
