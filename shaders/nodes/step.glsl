// Node 'step': 0 where x < edge, else 1; derivative 0
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// The C++ reference and its derivative rule: core/nodes/shaping_nodes.cpp (the same formula and branches).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
float relevo_step1(float x, float edge) { return x < edge ? 0.0 : 1.0; }
vec3 relevo_step1_jet(vec3 x, float edge) { return vec3(relevo_step1(x.x, edge), 0.0, 0.0); }

void node_step(float x, float edge, out float out_) { out_ = relevo_step1(x, edge); }
void node_step(vec2 x, float edge, out vec2 out_) { out_ = vec2(relevo_step1(x.x, edge), relevo_step1(x.y, edge)); }
void node_step(vec3 x, float edge, out vec3 out_) { out_ = vec3(relevo_step1(x.x, edge), relevo_step1(x.y, edge), relevo_step1(x.z, edge)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl), component by component.
void node_step_jet(vec3 x, float edge, out vec3 out_) { out_ = relevo_step1_jet(x, edge); }
void node_step_jet(mat3x2 x, float edge, out mat3x2 out_) {
    out_ = relevo_jetVec2(relevo_step1_jet(relevo_jetAt(x, 0), edge), relevo_step1_jet(relevo_jetAt(x, 1), edge));
}
void node_step_jet(mat3 x, float edge, out mat3 out_) {
    out_ = relevo_jetVec3(relevo_step1_jet(relevo_jetAt(x, 0), edge), relevo_step1_jet(relevo_jetAt(x, 1), edge), relevo_step1_jet(relevo_jetAt(x, 2), edge));
}
