// The interpreter as a material: the functions the stage templates call, with the graph read from
// the interpreter's buffers instead of generated code (core/graph_program.h, interpreterMaterial).
// Entries: 0 the displacement, 1 the base colour, 2 the probe (InterpreterEntry).
#pragma relevo include "interpreter/interpreter.glsl"

float relevo_displacement(vec3 posObject, vec2 uv, vec3 normalObject) {
    return relevo_interpret(0, posObject, uv, normalObject).x;
}
vec3 relevo_displacementJet(mat3 posObject, mat3x2 uv, mat3 normalObject) {
    return relevo_interpFloatJet(relevo_interpretJet(0, posObject, uv, normalObject));
}
vec3 relevo_baseColor(vec3 posObject, vec2 uv, vec3 normalObject) {
#ifdef RELEVO_INTERP_CONSTANT_BASE_COLOR
    return relevo_interpConstantEntry(1);
#else
    return relevo_interpret(1, posObject, uv, normalObject);
#endif
}
vec3 relevo_probe(vec3 posObject, vec2 uv, vec3 normalObject) { return relevo_interpret(2, posObject, uv, normalObject); }
mat3 relevo_probeJet(mat3 posObject, mat3x2 uv, mat3 normalObject) { return relevo_interpretJet(2, posObject, uv, normalObject); }
