// Node 'checker': Blender's Checker Texture, color1 where ⌊x⌋ + ⌊y⌋ + ⌊z⌋ of vector · scale is odd
// (C++ twin: core/nodes/pattern_nodes.cpp). Piecewise constant: every derivative is 0.
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// Written once on float jets (lib/alu.glsl); the value functions run them with zero derivatives.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
float relevo_checkerFac(vec3 v, float scale) {
    float s = relevo_cellOf(v.x * scale) + relevo_cellOf(v.y * scale) + relevo_cellOf(v.z * scale);
    return s - 2.0 * floor(s * 0.5) == 1.0 ? 1.0 : 0.0;
}
void node_checker(vec3 vector, float scale, vec3 color1, vec3 color2, out vec3 color, out float fac) {
    fac = relevo_checkerFac(vector, scale);
    color = fac == 1.0 ? color1 : color2;
}

// Its jet: constant values.
void node_checker_jet(mat3 vector, float scale, vec3 color1, vec3 color2, out mat3 color, out vec3 fac) {
    float f = relevo_checkerFac(vector[0], scale);
    fac = vec3(f, 0.0, 0.0);
    color = relevo_jetConstant(f == 1.0 ? color1 : color2);
}
