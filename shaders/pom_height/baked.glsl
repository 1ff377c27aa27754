// POM heights from the baked texture. The assembler splices one of shaders/pom_height/ in for
// the pom_height pragma (core/glsl_generator.h, ProgramVariant).
const int RELEVO_POM_HEIGHT_SOURCE = 0;
