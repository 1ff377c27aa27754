// POM heights from the graph at every step of the march. The assembler splices one of
// shaders/pom_height/ in for the pom_height pragma (core/glsl_generator.h, ProgramVariant).
const int RELEVO_POM_HEIGHT_SOURCE = 1;
