// The bake writes the height alone (the undisplaced normal beside it): what POM's baked heights need
// when its normals come from the graph, at a value evaluation per texel instead of a jet's. The
// assembler splices one of shaders/bake/ in for the bake_normals pragma (core/glsl_generator.h,
// ProgramVariant::bakeNormals).
const bool RELEVO_BAKE_NORMALS = false;
