// Node 'split': the components of a vec3
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
void node_split(vec3 v, out float x, out float y, out float z) {
    x = v.x;
    y = v.y;
    z = v.z;
}
