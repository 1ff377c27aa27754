// Node 'map_range': Blender's Map Range: linear, stepped, smoothstep or smootherstep, optionally clamped
// Calling convention: void node_<type>([surface point], inputs, parameters, [image], out outputs) — see core/glsl_generator.cpp;
// each argument is named as its pin or parameter, with a trailing _ where GLSL reserves the name (tests/core/glsl_signature_test.cpp).
// The C++ reference and its derivative rule: core/nodes/shaping_nodes.cpp (the same formula and branches).
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/alu.glsl"
// interpolation: 0 linear, 1 stepped, 2 smoothstep, 3 smootherstep; clamp (linear and stepped) to the to-range.
float relevo_map_range1(float x, float from_min, float from_max, float to_min, float to_max, int interpolation, float steps,
                        int clamp_result) {
    float factor = (x - from_min) / (from_max - from_min);
    if (interpolation == 1) {
        factor = steps > 0.0 ? floor(factor * (steps + 1.0)) / steps : 0.0;
    } else if (interpolation == 2) {
        factor = relevo_unitSmoothstep(factor);
    } else if (interpolation == 3) {
        float t = clamp(factor, 0.0, 1.0);
        factor = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
    }
    float result = to_min + factor * (to_max - to_min);
    if (clamp_result != 0 && interpolation <= 1) result = clamp(result, min(to_min, to_max), max(to_min, to_max));
    return result;
}
vec3 relevo_map_range1_jet(vec3 x, float from_min, float from_max, float to_min, float to_max, int interpolation, float steps,
                           int clamp_result) {
    vec3 factor = (x - vec3(from_min, 0.0, 0.0)) / (from_max - from_min);
    if (interpolation == 1) {
        factor = steps > 0.0 ? relevo_jetFloor(factor * (steps + 1.0)) / steps : vec3(0.0);
    } else if (interpolation == 2) {
        factor = relevo_unitSmoothstepJet(factor);
    } else if (interpolation == 3) {
        vec3 t = relevo_jetClamp(factor, 0.0, 1.0);
        factor = relevo_jetChain(t, t.x * t.x * t.x * (t.x * (t.x * 6.0 - 15.0) + 10.0), 30.0 * t.x * t.x * (t.x - 1.0) * (t.x - 1.0));
    }
    vec3 result = vec3(to_min, 0.0, 0.0) + factor * (to_max - to_min);
    if (clamp_result != 0 && interpolation <= 1) result = relevo_jetClamp(result, min(to_min, to_max), max(to_min, to_max));
    return result;
}

void node_map_range(float value, float from_min, float from_max, float to_min, float to_max, int interpolation_type, float steps, int clamp_, out float out_) { out_ = relevo_map_range1(value, from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_); }
void node_map_range(vec2 value, float from_min, float from_max, float to_min, float to_max, int interpolation_type, float steps, int clamp_, out vec2 out_) { out_ = vec2(relevo_map_range1(value.x, from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_), relevo_map_range1(value.y, from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_)); }
void node_map_range(vec3 value, float from_min, float from_max, float to_min, float to_max, int interpolation_type, float steps, int clamp_, out vec3 out_) { out_ = vec3(relevo_map_range1(value.x, from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_), relevo_map_range1(value.y, from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_), relevo_map_range1(value.z, from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_)); }

// Its jet: the value with its derivatives along two tangents (lib/jet.glsl), component by component.
void node_map_range_jet(vec3 value, float from_min, float from_max, float to_min, float to_max, int interpolation_type, float steps, int clamp_, out vec3 out_) { out_ = relevo_map_range1_jet(value, from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_); }
void node_map_range_jet(mat3x2 value, float from_min, float from_max, float to_min, float to_max, int interpolation_type, float steps, int clamp_, out mat3x2 out_) {
    out_ = relevo_jetVec2(relevo_map_range1_jet(relevo_jetAt(value, 0), from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_), relevo_map_range1_jet(relevo_jetAt(value, 1), from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_));
}
void node_map_range_jet(mat3 value, float from_min, float from_max, float to_min, float to_max, int interpolation_type, float steps, int clamp_, out mat3 out_) {
    out_ = relevo_jetVec3(relevo_map_range1_jet(relevo_jetAt(value, 0), from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_), relevo_map_range1_jet(relevo_jetAt(value, 1), from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_), relevo_map_range1_jet(relevo_jetAt(value, 2), from_min, from_max, to_min, to_max, interpolation_type, steps, clamp_));
}
