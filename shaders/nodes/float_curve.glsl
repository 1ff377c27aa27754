// Node 'float_curve': a monotone cubic through up to 8 points (lib/ramp_curve.glsl)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/ramp_curve.glsl"
void node_float_curve(float value, int points, vec2 point_1, vec2 point_2, vec2 point_3, vec2 point_4, vec2 point_5, vec2 point_6, vec2 point_7, vec2 point_8, out float value_) {
    float slope;
    value_ = relevo_floatCurve(value, points, vec2[RELEVO_RAMP_SLOTS](point_1, point_2, point_3, point_4, point_5, point_6, point_7, point_8), slope);
}

// Its jet: the curve with its slope times the input's derivatives.
void node_float_curve_jet(vec3 value, int points, vec2 point_1, vec2 point_2, vec2 point_3, vec2 point_4, vec2 point_5, vec2 point_6, vec2 point_7, vec2 point_8, out vec3 value_) {
    float slope;
    float y = relevo_floatCurve(value.x, points, vec2[RELEVO_RAMP_SLOTS](point_1, point_2, point_3, point_4, point_5, point_6, point_7, point_8), slope);
    value_ = relevo_jetChain(value, y, slope);
}
