// Node 'smoothstep': t²(3 − 2t), t = clamp((x − edge0) / (edge1 − edge0), 0, 1)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// The C++ reference and its derivative rule: core/nodes/shaping_nodes.cpp (the same formula and branches).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
float relevo_smoothstep1(float x, float edge0, float edge1) { return relevo_smoothstepOf(edge0, edge1, x); }
vec3 relevo_smoothstep1_jet(vec3 x, float edge0, float edge1) { return relevo_smoothstepOfJet(edge0, edge1, x); }

void node_smoothstep(float x, float edge0, float edge1, out float out_) { out_ = relevo_smoothstep1(x, edge0, edge1); }
void node_smoothstep(vec2 x, float edge0, float edge1, out vec2 out_) { out_ = vec2(relevo_smoothstep1(x.x, edge0, edge1), relevo_smoothstep1(x.y, edge0, edge1)); }
void node_smoothstep(vec3 x, float edge0, float edge1, out vec3 out_) { out_ = vec3(relevo_smoothstep1(x.x, edge0, edge1), relevo_smoothstep1(x.y, edge0, edge1), relevo_smoothstep1(x.z, edge0, edge1)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl), component by component.
void node_smoothstep_jet(vec3 x, float edge0, float edge1, out vec3 out_) { out_ = relevo_smoothstep1_jet(x, edge0, edge1); }
void node_smoothstep_jet(mat3x2 x, float edge0, float edge1, out mat3x2 out_) {
    out_ = relevo_jetVec2(relevo_smoothstep1_jet(relevo_jetAt(x, 0), edge0, edge1), relevo_smoothstep1_jet(relevo_jetAt(x, 1), edge0, edge1));
}
void node_smoothstep_jet(mat3 x, float edge0, float edge1, out mat3 out_) {
    out_ = relevo_jetVec3(relevo_smoothstep1_jet(relevo_jetAt(x, 0), edge0, edge1), relevo_smoothstep1_jet(relevo_jetAt(x, 1), edge0, edge1), relevo_smoothstep1_jet(relevo_jetAt(x, 2), edge0, edge1));
}
