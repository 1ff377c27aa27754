// The bake writes the displaced surface's normal beside the height. The assembler splices one of
// shaders/bake/ in for the bake_normals pragma (core/glsl_generator.h, ProgramVariant::bakeNormals).
const bool RELEVO_BAKE_NORMALS = true;
