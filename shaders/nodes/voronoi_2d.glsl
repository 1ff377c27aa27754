// Node 'voronoi_2d': Worley/Voronoi noise of uv · scale over 9 cells (lib/voronoi.glsl)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/voronoi.glsl"

void node_voronoi_2d(vec2 uv, float scale, float jitter, int feature, int metric, out float distance_, out vec3 color) {
    vec3 gradient;
    distance_ = relevo_voronoi(vec3(uv * scale, 0.0), true, jitter, feature, metric, relevo_voronoiPasses(feature), gradient, color);
}

void node_voronoi_2d_jet(mat3x2 uv, float scale, float jitter, int feature, int metric, out vec3 distance_, out mat3 color) {
    vec3 gradient, c;
    float d = relevo_voronoi(vec3(uv[0] * scale, 0.0), true, jitter, feature, metric, relevo_voronoiPasses(feature), gradient, c);
    distance_ = vec3(d, scale * dot(gradient.xy, uv[1]), scale * dot(gradient.xy, uv[2]));
    color = relevo_jetConstant(c);
}
