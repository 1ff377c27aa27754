// Node 'uv': the surface parameter (u, v)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_uv(vec3 posObject, vec2 uv, vec3 normalObject, out vec2 result) { result = uv; }
