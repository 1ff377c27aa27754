// Node 'split': the components of a vec3
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_split(vec3 v, out float x, out float y, out float z) {
    x = v.x;
    y = v.y;
    z = v.z;
}

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_split_jet(mat3 v, out vec3 x, out vec3 y, out vec3 z) {
    x = relevo_jetComponent(v, 0);
    y = relevo_jetComponent(v, 1);
    z = relevo_jetComponent(v, 2);
}
