// Node 'float_curve': a monotone cubic through up to 8 points (lib/ramp_curve.glsl)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/ramp_curve.glsl"
void node_float_curve(float value, int points, vec2 point1, vec2 point2, vec2 point3, vec2 point4, vec2 point5, vec2 point6, vec2 point7, vec2 point8, out float result) {
    float slope;
    result = relevo_floatCurve(value, points, vec2[RELEVO_RAMP_SLOTS](point1, point2, point3, point4, point5, point6, point7, point8), slope);
}

// Its jet: the curve with its slope times the input's derivatives.
void node_float_curve_jet(vec3 value, int points, vec2 point1, vec2 point2, vec2 point3, vec2 point4, vec2 point5, vec2 point6, vec2 point7, vec2 point8, out vec3 result) {
    float slope;
    float y = relevo_floatCurve(value.x, points, vec2[RELEVO_RAMP_SLOTS](point1, point2, point3, point4, point5, point6, point7, point8), slope);
    result = relevo_jetChain(value, y, slope);
}
