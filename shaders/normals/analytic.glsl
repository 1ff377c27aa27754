// Per-pixel normals: exact, from the graph's jet (lib/displaced_surface.glsl). The assembler splices one file of shaders/normals/
// in for the normals pragma, so the front end drops the other paths (ProgramVariant in
// core/glsl_generator.h). The values are those of relevo::NormalSource.
const int RELEVO_NORMAL_SOURCE = 2;
