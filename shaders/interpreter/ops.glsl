// The graph interpreter's op codes: core/graph_program.cpp interpreterOps() in the same order
// (tests/render/interpreter_test.cpp checks that the numbers agree).
#ifndef RELEVO_INTERPRETER_OPS_GLSL
#define RELEVO_INTERPRETER_OPS_GLSL
#define RELEVO_OP_ABS 0
#define RELEVO_OP_ADD 1
#define RELEVO_OP_CLAMP 2
#define RELEVO_OP_COLOR 3
#define RELEVO_OP_COMBINE 4
#define RELEVO_OP_CONSTANT 5
#define RELEVO_OP_CONSTANT_VEC3 6
#define RELEVO_OP_DIVIDE 7
#define RELEVO_OP_FBM 8
#define RELEVO_OP_IMAGE_HEIGHT 9
#define RELEVO_OP_MAX 10
#define RELEVO_OP_MIN 11
#define RELEVO_OP_MIX 12
#define RELEVO_OP_MULTIPLY 13
#define RELEVO_OP_NOISE 14
#define RELEVO_OP_PARAMETER 15
#define RELEVO_OP_POW 16
#define RELEVO_OP_REMAP 17
#define RELEVO_OP_RIDGED_MULTIFRACTAL 18
#define RELEVO_OP_SIN 19
#define RELEVO_OP_SPLIT 20
#define RELEVO_OP_STRIPES 21
#define RELEVO_OP_SUBTRACT 22
#define RELEVO_OP_TRANSFORM 23
#define RELEVO_OP_TURBULENCE 24
#define RELEVO_OP_SPLAT 25
#define RELEVO_OP_COLOR_RAMP 26
#define RELEVO_OP_FLOAT_CURVE 27
#endif  // RELEVO_INTERPRETER_OPS_GLSL
