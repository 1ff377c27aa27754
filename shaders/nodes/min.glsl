// Node 'min': min(a, b)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_min(float a, float b, out float out_) { out_ = min(a, b); }
void node_min(vec2 a, vec2 b, out vec2 out_) { out_ = min(a, b); }
void node_min(vec3 a, vec3 b, out vec3 out_) { out_ = min(a, b); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
// Where a = b the derivative is a's (docs/MATH.md).
void node_min_jet(vec3 a, vec3 b, out vec3 out_) { out_ = relevo_jetSelect(a.x <= b.x, a, b); }
void node_min_jet(mat3x2 a, mat3x2 b, out mat3x2 out_) { out_ = relevo_jetSelect(lessThanEqual(a[0], b[0]), a, b); }
void node_min_jet(mat3 a, mat3 b, out mat3 out_) { out_ = relevo_jetSelect(lessThanEqual(a[0], b[0]), a, b); }
