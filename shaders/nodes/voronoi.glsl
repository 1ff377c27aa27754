// Node 'voronoi': Worley/Voronoi noise of p · scale over 27 cells (lib/voronoi.glsl)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/voronoi.glsl"

void node_voronoi(vec3 p, float scale, float jitter, int feature, int metric, out float distance_, out vec3 color) {
    vec3 gradient;
    distance_ = relevo_voronoi(p * scale, false, jitter, feature, metric, relevo_voronoiPasses(feature), gradient, color);
}

// Its jet: distance' = scale · ∇distance · p'; the colour is constant per cell.
void node_voronoi_jet(mat3 p, float scale, float jitter, int feature, int metric, out vec3 distance_, out mat3 color) {
    vec3 gradient, c;
    float d = relevo_voronoi(p[0] * scale, false, jitter, feature, metric, relevo_voronoiPasses(feature), gradient, c);
    distance_ = vec3(d, scale * dot(gradient, p[1]), scale * dot(gradient, p[2]));
    color = relevo_jetConstant(c);
}
