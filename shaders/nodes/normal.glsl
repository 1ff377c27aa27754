// Node 'normal': the undisplaced object-space unit normal
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_normal(vec3 posObject, vec2 uv, vec3 normalObject, out vec3 result) { result = normalObject; }
