// Node 'terrace': flat terraces of height 1 / steps with smoothstep risers over the last `smoothness` of each
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// The C++ reference and its derivative rule: core/nodes/shaping_nodes.cpp (the same formula and branches).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
float relevo_terrace1(float x, int steps, float smoothness) {
    float n = float(steps), k = x * n, base = floor(k);
    if (smoothness <= 0.0) return base / n;
    return (base + relevo_unitSmoothstep((k - base - (1.0 - smoothness)) / smoothness)) / n;
}
vec3 relevo_terrace1_jet(vec3 x, int steps, float smoothness) {
    float n = float(steps);
    vec3 k = x * n, base = relevo_jetFloor(k);
    if (smoothness <= 0.0) return base / n;
    return (base + relevo_unitSmoothstepJet((k - base - vec3(1.0 - smoothness, 0.0, 0.0)) / smoothness)) / n;
}

void node_terrace(float x, int steps, float smoothness, out float out_) { out_ = relevo_terrace1(x, steps, smoothness); }
void node_terrace(vec2 x, int steps, float smoothness, out vec2 out_) { out_ = vec2(relevo_terrace1(x.x, steps, smoothness), relevo_terrace1(x.y, steps, smoothness)); }
void node_terrace(vec3 x, int steps, float smoothness, out vec3 out_) { out_ = vec3(relevo_terrace1(x.x, steps, smoothness), relevo_terrace1(x.y, steps, smoothness), relevo_terrace1(x.z, steps, smoothness)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl), component by component.
void node_terrace_jet(vec3 x, int steps, float smoothness, out vec3 out_) { out_ = relevo_terrace1_jet(x, steps, smoothness); }
void node_terrace_jet(mat3x2 x, int steps, float smoothness, out mat3x2 out_) {
    out_ = relevo_jetVec2(relevo_terrace1_jet(relevo_jetAt(x, 0), steps, smoothness), relevo_terrace1_jet(relevo_jetAt(x, 1), steps, smoothness));
}
void node_terrace_jet(mat3 x, int steps, float smoothness, out mat3 out_) {
    out_ = relevo_jetVec3(relevo_terrace1_jet(relevo_jetAt(x, 0), steps, smoothness), relevo_terrace1_jet(relevo_jetAt(x, 1), steps, smoothness), relevo_terrace1_jet(relevo_jetAt(x, 2), steps, smoothness));
}
