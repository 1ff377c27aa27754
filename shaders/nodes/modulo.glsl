// Node 'modulo': x − d · ⌊x / d⌋ (GLSL mod); the derivative is x's
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// The C++ reference and its derivative rule: core/nodes/shaping_nodes.cpp (the same formula and branches).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
float relevo_modulo1(float x, float d) { return x - d * floor(x / d); }
vec3 relevo_modulo1_jet(vec3 x, float d) { return x - d * relevo_jetFloor(x / d); }

void node_modulo(float x, float divisor, out float out_) { out_ = relevo_modulo1(x, divisor); }
void node_modulo(vec2 x, float divisor, out vec2 out_) { out_ = vec2(relevo_modulo1(x.x, divisor), relevo_modulo1(x.y, divisor)); }
void node_modulo(vec3 x, float divisor, out vec3 out_) { out_ = vec3(relevo_modulo1(x.x, divisor), relevo_modulo1(x.y, divisor), relevo_modulo1(x.z, divisor)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl), component by component.
void node_modulo_jet(vec3 x, float divisor, out vec3 out_) { out_ = relevo_modulo1_jet(x, divisor); }
void node_modulo_jet(mat3x2 x, float divisor, out mat3x2 out_) {
    out_ = relevo_jetVec2(relevo_modulo1_jet(relevo_jetAt(x, 0), divisor), relevo_modulo1_jet(relevo_jetAt(x, 1), divisor));
}
void node_modulo_jet(mat3 x, float divisor, out mat3 out_) {
    out_ = relevo_jetVec3(relevo_modulo1_jet(relevo_jetAt(x, 0), divisor), relevo_modulo1_jet(relevo_jetAt(x, 1), divisor), relevo_modulo1_jet(relevo_jetAt(x, 2), divisor));
}
