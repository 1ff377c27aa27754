// Node 'fract': x − ⌊x⌋; the derivative is x's
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// The C++ reference and its derivative rule: core/nodes/shaping_nodes.cpp (the same formula and branches).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
float relevo_fract1(float x) { return x - floor(x); }
vec3 relevo_fract1_jet(vec3 x) { return x - relevo_jetFloor(x); }

void node_fract(float x, out float out_) { out_ = relevo_fract1(x); }
void node_fract(vec2 x, out vec2 out_) { out_ = vec2(relevo_fract1(x.x), relevo_fract1(x.y)); }
void node_fract(vec3 x, out vec3 out_) { out_ = vec3(relevo_fract1(x.x), relevo_fract1(x.y), relevo_fract1(x.z)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl), component by component.
void node_fract_jet(vec3 x, out vec3 out_) { out_ = relevo_fract1_jet(x); }
void node_fract_jet(mat3x2 x, out mat3x2 out_) {
    out_ = relevo_jetVec2(relevo_fract1_jet(relevo_jetAt(x, 0)), relevo_fract1_jet(relevo_jetAt(x, 1)));
}
void node_fract_jet(mat3 x, out mat3 out_) {
    out_ = relevo_jetVec3(relevo_fract1_jet(relevo_jetAt(x, 0)), relevo_fract1_jet(relevo_jetAt(x, 1)), relevo_fract1_jet(relevo_jetAt(x, 2)));
}
