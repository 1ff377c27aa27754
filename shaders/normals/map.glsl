// Per-pixel normals: the baked tangent-space normal map. The assembler splices one file of shaders/normals/
// in for the normals pragma, so the front end drops the other paths (ProgramVariant in
// core/glsl_generator.h). The values are those of relevo::NormalSource.
const int RELEVO_NORMAL_SOURCE = 1;
