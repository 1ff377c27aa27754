// Node 'floor': ⌊x⌋; derivative 0
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// The C++ reference and its derivative rule: core/nodes/shaping_nodes.cpp (the same formula and branches).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
float relevo_floor1(float x) { return floor(x); }
vec3 relevo_floor1_jet(vec3 x) { return relevo_jetFloor(x); }

void node_floor(float x, out float out_) { out_ = relevo_floor1(x); }
void node_floor(vec2 x, out vec2 out_) { out_ = vec2(relevo_floor1(x.x), relevo_floor1(x.y)); }
void node_floor(vec3 x, out vec3 out_) { out_ = vec3(relevo_floor1(x.x), relevo_floor1(x.y), relevo_floor1(x.z)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl), component by component.
void node_floor_jet(vec3 x, out vec3 out_) { out_ = relevo_floor1_jet(x); }
void node_floor_jet(mat3x2 x, out mat3x2 out_) {
    out_ = relevo_jetVec2(relevo_floor1_jet(relevo_jetAt(x, 0)), relevo_floor1_jet(relevo_jetAt(x, 1)));
}
void node_floor_jet(mat3 x, out mat3 out_) {
    out_ = relevo_jetVec3(relevo_floor1_jet(relevo_jetAt(x, 0)), relevo_floor1_jet(relevo_jetAt(x, 1)), relevo_floor1_jet(relevo_jetAt(x, 2)));
}
