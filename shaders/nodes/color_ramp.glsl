// Node 'color_ramp': fac → colour through up to 8 stops (lib/ramp_curve.glsl)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/ramp_curve.glsl"
void node_color_ramp(float fac, int interpolation, int stops, float p1, vec3 c1, float p2, vec3 c2, float p3, vec3 c3, float p4, vec3 c4, float p5, vec3 c5, float p6, vec3 c6, float p7, vec3 c7, float p8, vec3 c8, out vec3 color) {
    vec3 slope;
    color = relevo_colorRamp(fac, interpolation, stops, float[RELEVO_RAMP_SLOTS](p1, p2, p3, p4, p5, p6, p7, p8), vec3[RELEVO_RAMP_SLOTS](c1, c2, c3, c4, c5, c6, c7, c8), slope);
}

// Its jet: the colour with d colour / dt times fac's derivatives.
void node_color_ramp_jet(vec3 fac, int interpolation, int stops, float p1, vec3 c1, float p2, vec3 c2, float p3, vec3 c3, float p4, vec3 c4, float p5, vec3 c5, float p6, vec3 c6, float p7, vec3 c7, float p8, vec3 c8, out mat3 color) {
    vec3 slope;
    vec3 value = relevo_colorRamp(fac.x, interpolation, stops, float[RELEVO_RAMP_SLOTS](p1, p2, p3, p4, p5, p6, p7, p8), vec3[RELEVO_RAMP_SLOTS](c1, c2, c3, c4, c5, c6, c7, c8), slope);
    color = mat3(value, slope * fac.y, slope * fac.z);
}
