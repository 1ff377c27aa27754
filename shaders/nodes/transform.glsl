// Node 'transform': p · scale + translate
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
void node_transform(vec3 p, vec3 scale, vec3 translate, out vec3 out_) { out_ = p * scale + translate; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_transform_jet(mat3 p, vec3 scale, vec3 translate, out mat3 out_) {
    out_ = mat3(p[0] * scale + translate, p[1] * scale, p[2] * scale);
}
