// Node 'transform': p · scale + translate
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_transform(vec3 p, vec3 scale, vec3 translate, out vec3 result) { result = p * scale + translate; }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
void node_transform_jet(mat3 p, vec3 scale, vec3 translate, out mat3 result) {
    result = mat3(p[0] * scale + translate, p[1] * scale, p[2] * scale);
}
