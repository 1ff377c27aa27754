// Node 'reroute': x, unchanged (a point to bend a link through)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
void node_reroute(float x, out float out_) { out_ = x; }
void node_reroute(vec2 x, out vec2 out_) { out_ = x; }
void node_reroute(vec3 x, out vec3 out_) { out_ = x; }

// Its jet: the value with its derivatives along two tangents, unchanged.
void node_reroute_jet(vec3 x, out vec3 out_) { out_ = x; }
void node_reroute_jet(mat3x2 x, out mat3x2 out_) { out_ = x; }
void node_reroute_jet(mat3 x, out mat3 out_) { out_ = x; }
