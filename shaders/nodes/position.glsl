// Node 'position': the undisplaced object-space surface point
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_position(vec3 posObject, vec2 uv, vec3 normalObject, out vec3 result) { result = posObject; }
