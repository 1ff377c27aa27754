// Node 'transform': p · scale + translate
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_transform(vec3 p, vec3 scale, vec3 translate, out vec3 result) { result = p * scale + translate; }
