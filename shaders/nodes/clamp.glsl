// Node 'clamp': min(max(x, lo), hi)
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp.
#pragma relevo include "lib/jet.glsl"
void node_clamp(float x, float lo, float hi, out float result) { result = min(max(x, lo), hi); }
void node_clamp(vec2 x, float lo, float hi, out vec2 result) { result = min(max(x, lo), hi); }
void node_clamp(vec3 x, float lo, float hi, out vec3 result) { result = min(max(x, lo), hi); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl).
// The derivative passes where lo ≤ x ≤ hi, as min(max(x, lo), hi) with a's derivative at ties.
void node_clamp_jet(vec3 x, float lo, float hi, out vec3 result) {
    result = relevo_jetChain(x, min(max(x.x, lo), hi), step(lo, x.x) * step(x.x, hi));
}
void node_clamp_jet(mat3x2 x, float lo, float hi, out mat3x2 result) {
    result = relevo_jetChain(x, min(max(x[0], lo), hi), step(lo, x[0]) * step(x[0], vec2(hi)));
}
void node_clamp_jet(mat3 x, float lo, float hi, out mat3 result) {
    result = relevo_jetChain(x, min(max(x[0], lo), hi), step(lo, x[0]) * step(x[0], vec3(hi)));
}
