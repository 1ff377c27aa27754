// A validated graph lowered to a compact instruction list for the GPU graph interpreter
// (shaders/interpreter/): fixed programs, compiled once per driver, that evaluate any such list. A
// structural edit is then new buffer contents, not a new shader (docs/ARCHITECTURE.md, "The graph
// interpreter").
//
// Layout, shared with shaders/interpreter/interpreter.glsl:
//   code    — 4-int texels (an RGBA32I buffer texture). Texels 0..2 are the entries' headers
//             (first phase texel, phase count, result register, result dimension) for the
//             displacement, the base colour and the probe; texels 3..5 their preload headers (first
//             preload texel, preload count, 0, 0). Each entry then has its preloads, one texel per
//             constant (register, parameter texel, trace slot or -1, dimension), copied into their
//             registers before anything runs; its phase table, one texel per phase (first noise
//             instruction texel, their count, first other instruction texel, their count): a phase
//             runs its Perlin-noise instructions, then the others; and its instructions, two texels
//             each: (op, output register, first parameter texel, aux) and (input registers 0..2,
//             trace slot or -1); in float programs (GraphProgram::floatValues) an input may be
//             kInterpAccumulator or kInterpImmediate and the output kInterpNoStore.
//   params  — 4-float texels (RGBA32F): the parameters of each instruction, one texel each (the
//             Perlin family's packed into two; a float program's immediates in a texel of their own).
// Registers 0, 1 and 2 hold the surface point (position, uv, normal); the nodes that read them
// take no instruction. Every value sits in a vec3 register (a float in .x, a vec2 in .xy; jets in a
// mat3, lane by lane), so componentwise generic nodes run their vec3 form for any type.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/glsl_generator.h"

namespace relevo {

inline constexpr int kInterpreterRegisters = 32;        // RELEVO_INTERPRETER_REGISTERS
inline constexpr int kInterpreterImages = 8;            // RELEVO_INTERPRETER_IMAGES: image nodes per graph
inline constexpr int kInterpreterInstructions = 16384;  // RELEVO_INTERPRETER_INSTRUCTIONS, per entry
inline constexpr int kInterpreterSurfaceRegisters = 3;  // position, uv, normal

enum class InterpreterEntry { Displacement = 0, BaseColor = 1, Probe = 2 };
inline constexpr int kInterpreterEntries = 3;                          // RELEVO_INTERPRETER_ENTRIES
inline constexpr int kInterpreterHeaderTexels = 2 * kInterpreterEntries;  // headers, then preload headers

// The interpreter's op codes, in the order of their numbers: the node types it evaluates, then the
// float → vecN splat. shaders/interpreter/ops.glsl defines RELEVO_OP_<NAME> with the same numbers
// (a test checks it).
std::span<const std::string_view> interpreterOps();
inline constexpr std::string_view kSplatOp = "splat";
int interpreterOp(std::string_view name);  // -1 when the interpreter has no such op

// Families of node types whose interpreter cases sit behind a #define
// (shaders/interpreter/interpreter.glsl), so that graphs without them do not pay for them (llvmpipe
// runs every case of the switch, masked, for every instruction — and once per evaluation even when
// there is no such instruction; every driver compiles them). Only the Perlin family and the core
// arithmetic (add, subtract, multiply, min, max, constants, colour, split, stripes) are always
// there: abs, divide, clamp, mix, combine, parameter → arithmetic; value, simplex, fractal over simplex or
// value, domain warp → gradient noise; voronoi, fractal over Voronoi F1 → cellular; the pattern and
// colour nodes (checker, bricks, hex tiles, wave, gradient texture, mix colour, hsv) → patterns;
// colour ramp and float curve → ramps; pow, remap, sin, smoothstep, step, fract, floor, modulo,
// terrace, map range → shaping; transform and the vector nodes (dot, cross, length, distance,
// normalize, vector scale, vector rotate) → vectors; image height (a texture fetch) → images.
inline constexpr unsigned kInterpGradientNoise = 1u;
inline constexpr unsigned kInterpCellular = 2u;
inline constexpr unsigned kInterpPatterns = 4u;
inline constexpr unsigned kInterpRamps = 8u;
inline constexpr unsigned kInterpShaping = 16u;
inline constexpr unsigned kInterpVectors = 32u;
inline constexpr unsigned kInterpImages = 64u;
inline constexpr unsigned kInterpArithmetic = 128u;
inline constexpr std::string_view kInterpGradientNoiseDefine = "RELEVO_INTERP_GRADIENT_NOISE";
inline constexpr std::string_view kInterpCellularDefine = "RELEVO_INTERP_CELLULAR";
inline constexpr std::string_view kInterpPatternsDefine = "RELEVO_INTERP_PATTERNS";
inline constexpr std::string_view kInterpRampsDefine = "RELEVO_INTERP_RAMPS";
inline constexpr std::string_view kInterpShapingDefine = "RELEVO_INTERP_SHAPING";
inline constexpr std::string_view kInterpVectorsDefine = "RELEVO_INTERP_VECTORS";
inline constexpr std::string_view kInterpImagesDefine = "RELEVO_INTERP_IMAGES";
inline constexpr std::string_view kInterpArithmeticDefine = "RELEVO_INTERP_ARITHMETIC";
inline constexpr std::string_view kInterpConstantBaseColorDefine = "RELEVO_INTERP_CONSTANT_BASE_COLOR";
// A float program (GraphProgram::floatValues): the interpreter's float loops
// (shaders/interpreter/float_interpreter.glsl) run it, with its float values in
// kInterpreterFloatRegisters variables (registers 3..10) instead of an indexed array.
inline constexpr std::string_view kInterpFloatValuesDefine = "RELEVO_INTERP_FLOAT_VALUES";
inline constexpr int kInterpreterFloatRegisters = 8;  // RELEVO_INTERP_FLOAT_REGISTERS
// The core's ops that have a float form the interpreter's float loops run (kInterpFloatValuesDefine).
bool isFloatCoreOp(std::string_view type);
// In the float loops an input register may also be one of these (RELEVO_INTERP_ACCUMULATOR,
// RELEVO_INTERP_IMMEDIATE): the previous instruction's result in the same batch, or lane k of the
// instruction's first parameter texel; an output register kInterpNoStore is not stored.
inline constexpr int kInterpAccumulator = -1;
inline constexpr int kInterpImmediate = -2;
inline constexpr int kInterpNoStore = -1;
// The families one node's instruction needs (0 for the others).
unsigned interpreterFamilies(const Graph& graph, const Node& node);

struct GraphProgram {
    std::vector<std::int32_t> code;  // 4 per texel
    std::vector<float> params;       // 4 per texel
    std::vector<SamplerBinding> images;  // unit = slot in u_interpImages
    int registers = 0;                   // the most registers an entry uses
    int instructions = 0;                // over all entries
    int phases = 0;                      // over all entries
    std::vector<NodeId> traced;          // lowerGraphForTrace: the node whose first output each trace slot holds
    unsigned families = 0;               // kInterp* bits: the case families interpreterMaterial enables
    // The base colour is the output node's own colour (its input is unlinked): its entry is one
    // constant, which the material then reads without a pass of the interpreter (kInterpConstantBaseColorDefine).
    bool constantBaseColor = false;
    // No family; every instruction but the Perlin family's is a float op of the core (isFloatCoreOp
    // with a float result); every constant a float (but a constant base colour); and at most
    // kInterpreterFloatRegisters values live at once: the usual displacement graph, which the float
    // loops run (kInterpFloatValuesDefine).
    bool floatValues = false;
};

// Lowers the displacement, base colour and probe (options.probe; else the displacement) of a
// validated graph. Fails (ErrorCode::Limit, saying why) when the graph needs more registers, image
// nodes or instructions than the interpreter has: such a graph draws only through its generated programs.
Result<GraphProgram> lowerGraph(const Graph& graph, const ValidatedGraph& validated, const GenerateOptions& options);

// The same, with a probe entry that evaluates every node but the output and the surface-point nodes,
// recording each one's first output in a trace slot (GraphProgram::traced): what node previews need,
// in one pass over the graph instead of one pass per node.
Result<GraphProgram> lowerGraphForTrace(const Graph& graph, const ValidatedGraph& validated);

// The interpreter as a material for assembleProgram: the same templates, any graph. Its samplers
// are the program's images; it declares no per-node uniforms. traced: the eval program also writes
// every traced value (shaders/interpreter/trace_material.glsl; compute only).
MaterialGlsl interpreterMaterial(const GraphProgram& program, bool traced = false);

}  // namespace relevo
