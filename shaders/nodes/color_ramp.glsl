// Node 'color_ramp': fac → colour through up to 8 stops (lib/ramp_curve.glsl)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/ramp_curve.glsl"
void node_color_ramp(float fac, int interpolation, int stops, float position_1, vec3 color_1, float position_2, vec3 color_2, float position_3, vec3 color_3, float position_4, vec3 color_4, float position_5, vec3 color_5, float position_6, vec3 color_6, float position_7, vec3 color_7, float position_8, vec3 color_8, out vec3 color) {
    vec3 slope;
    color = relevo_colorRamp(fac, interpolation, stops, float[RELEVO_RAMP_SLOTS](position_1, position_2, position_3, position_4, position_5, position_6, position_7, position_8), vec3[RELEVO_RAMP_SLOTS](color_1, color_2, color_3, color_4, color_5, color_6, color_7, color_8), slope);
}

// Its jet: the colour with d colour / dt times fac's derivatives.
void node_color_ramp_jet(vec3 fac, int interpolation, int stops, float position_1, vec3 color_1, float position_2, vec3 color_2, float position_3, vec3 color_3, float position_4, vec3 color_4, float position_5, vec3 color_5, float position_6, vec3 color_6, float position_7, vec3 color_7, float position_8, vec3 color_8, out mat3 color) {
    vec3 slope;
    vec3 value = relevo_colorRamp(fac.x, interpolation, stops, float[RELEVO_RAMP_SLOTS](position_1, position_2, position_3, position_4, position_5, position_6, position_7, position_8), vec3[RELEVO_RAMP_SLOTS](color_1, color_2, color_3, color_4, color_5, color_6, color_7, color_8), slope);
    color = mat3(value, slope * fac.y, slope * fac.z);
}
