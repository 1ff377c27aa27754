// The graph interpreter: evaluates any graph that core/graph_program.cpp lowered into the code and
// parameter buffers (its header documents the layout), by looping over the instructions and calling
// the node library's own functions, so values are those of the generated programs. One fixed text:
// a driver compiles it once, and a structural edit only changes the buffers.
//
// Registers: values in vec3s (a float in .x, a vec2 in .xy), jets in mat3s lane by lane (a float jet
// (v, d1, d2) is row 0: r[0].x, r[1].x, r[2].x). Generic nodes are componentwise, so their vec3 (mat3)
// forms serve every type. Register, texel and octave indices are masked or clamped, so bad buffer
// contents give wrong values, never an out-of-bounds access or an endless loop.
#pragma relevo include "interpreter/ops.glsl"
#pragma relevo include "lib/jet.glsl"
#pragma relevo include "lib/fractal.glsl"
#pragma relevo include "nodes/abs.glsl"
#pragma relevo include "nodes/add.glsl"
#pragma relevo include "nodes/clamp.glsl"
#pragma relevo include "nodes/color.glsl"
#pragma relevo include "nodes/combine.glsl"
#pragma relevo include "nodes/constant.glsl"
#pragma relevo include "nodes/constant_vec3.glsl"
#pragma relevo include "nodes/divide.glsl"
#pragma relevo include "nodes/image_height.glsl"
#pragma relevo include "nodes/max.glsl"
#pragma relevo include "nodes/min.glsl"
#pragma relevo include "nodes/mix.glsl"
#pragma relevo include "nodes/multiply.glsl"
#pragma relevo include "lib/noise.glsl"
#pragma relevo include "nodes/parameter.glsl"
#pragma relevo include "nodes/pow.glsl"
#pragma relevo include "nodes/remap.glsl"
#pragma relevo include "nodes/sin.glsl"
#pragma relevo include "nodes/split.glsl"
#pragma relevo include "nodes/stripes.glsl"
#pragma relevo include "nodes/subtract.glsl"
#pragma relevo include "nodes/transform.glsl"
// Cheap ALU nodes: their cases sit in both switches below.
#pragma relevo include "nodes/smoothstep.glsl"
#pragma relevo include "nodes/step.glsl"
#pragma relevo include "nodes/fract.glsl"
#pragma relevo include "nodes/floor.glsl"
#pragma relevo include "nodes/modulo.glsl"
#pragma relevo include "nodes/terrace.glsl"
#pragma relevo include "nodes/map_range.glsl"
#pragma relevo include "nodes/dot_product.glsl"
#pragma relevo include "nodes/cross_product.glsl"
#pragma relevo include "nodes/length.glsl"
#pragma relevo include "nodes/distance.glsl"
#pragma relevo include "nodes/normalize.glsl"
#pragma relevo include "nodes/vector_scale.glsl"
#pragma relevo include "nodes/vector_rotate.glsl"
#ifdef RELEVO_INTERP_PATTERNS
#pragma relevo include "nodes/checker.glsl"
#pragma relevo include "nodes/bricks.glsl"
#pragma relevo include "nodes/hex_tiles.glsl"
#pragma relevo include "nodes/wave.glsl"
#pragma relevo include "nodes/gradient_texture.glsl"
#pragma relevo include "nodes/mix_color.glsl"
#pragma relevo include "nodes/hsv.glsl"
#endif
#ifdef RELEVO_INTERP_RAMPS
#pragma relevo include "lib/ramp_curve.glsl"
#endif
// The noise bases, only where the material defines their family (core/graph_program.h,
// GraphProgram::families): a graph without them compiles none of their code. Each file is included
// once per stage, so what both families share comes first, under either.
#if defined(RELEVO_INTERP_GRADIENT_NOISE) || defined(RELEVO_INTERP_CELLULAR)
#pragma relevo include "lib/lattice_hash.glsl"
#endif
#ifdef RELEVO_INTERP_GRADIENT_NOISE
#pragma relevo include "nodes/value_noise.glsl"
#pragma relevo include "nodes/value_noise_2d.glsl"
#pragma relevo include "nodes/simplex.glsl"
#pragma relevo include "nodes/simplex_2d.glsl"
#pragma relevo include "nodes/domain_warp.glsl"
#endif
#ifdef RELEVO_INTERP_CELLULAR
#pragma relevo include "nodes/voronoi.glsl"
#pragma relevo include "nodes/voronoi_2d.glsl"
#endif

#ifndef RELEVO_INTERPRETER_GLSL
#define RELEVO_INTERPRETER_GLSL

const int RELEVO_INTERPRETER_REGISTERS = 32;  // a power of two: indices are masked with it
const int RELEVO_INTERPRETER_ENTRIES = 3;     // their headers, then their preload headers
const int RELEVO_INTERPRETER_IMAGES = 8;
const int RELEVO_INTERPRETER_INSTRUCTIONS = 16384;

// Reserved units (app/render/interpreter_buffers.h); the images take the image nodes' units from 2 on
// (kFirstImageUnit), slot by slot.
layout(binding = 30) uniform isamplerBuffer u_interpCode;
layout(binding = 31) uniform samplerBuffer u_interpParams;
layout(binding = 2) uniform sampler2D u_interpImages[RELEVO_INTERPRETER_IMAGES];

vec4 relevo_interpParam(int base, int k) { return texelFetch(u_interpParams, base + k); }

// The trace material (interpreter/trace_material.glsl) records each instruction's value that has a
// trace slot (texel 2's w, -1 for none); elsewhere tracing compiles to nothing.
#ifdef RELEVO_INTERPRETER_TRACE
#define RELEVO_INTERP_TRACE(slot, value) if ((slot) >= 0) relevo_interpTrace(slot, value)
#else
#define RELEVO_INTERP_TRACE(slot, value)
#endif
int relevo_interpRegister(int r) { return r & (RELEVO_INTERPRETER_REGISTERS - 1); }

// An entry's header: (first phase texel, phase count, result register, result dimension).
ivec4 relevo_interpEntry(int entry) {
    ivec4 h = texelFetch(u_interpCode, entry);
    return ivec4(h.x, clamp(h.y, 0, RELEVO_INTERPRETER_INSTRUCTIONS), relevo_interpRegister(h.z), h.w);
}
// An entry's preloads: (first preload texel, their count).
ivec2 relevo_interpPreloads(int entry) {
    ivec4 h = texelFetch(u_interpCode, RELEVO_INTERPRETER_ENTRIES + entry);
    return ivec2(h.x, clamp(h.y, 0, RELEVO_INTERPRETER_INSTRUCTIONS));
}
// A phase: (first noise instruction texel, their count, first other instruction texel, their count).
ivec4 relevo_interpPhase(ivec4 header, int phase) {
    ivec4 p = texelFetch(u_interpCode, header.x + phase);
    return ivec4(p.x, clamp(p.y, 0, RELEVO_INTERPRETER_INSTRUCTIONS), p.z, clamp(p.w, 0, RELEVO_INTERPRETER_INSTRUCTIONS));
}

// Zeroes the lanes past a result's dimension, as the generated programs pad a probe (a select, not a
// product: an unused lane may hold inf or NaN, e.g. of a float divide's 0 / 0).
vec3 relevo_interpPad(vec3 v, int dimension) { return vec3(v.x, dimension > 1 ? v.y : 0.0, dimension > 2 ? v.z : 0.0); }
mat3 relevo_interpPad(mat3 j, int dimension) {
    return mat3(relevo_interpPad(j[0], dimension), relevo_interpPad(j[1], dimension), relevo_interpPad(j[2], dimension));
}
// A preload (register, parameter texel, trace slot, dimension): the constant it puts in its register.
vec3 relevo_interpPreloadValue(ivec4 preload) { return relevo_interpPad(relevo_interpParam(preload.y, 0).xyz, preload.w); }

// Float and vec2 jets in and out of a mat3 register.
vec3 relevo_interpFloatJet(mat3 r) { return vec3(r[0].x, r[1].x, r[2].x); }
mat3x2 relevo_interpVec2Jet(mat3 r) { return mat3x2(r[0].xy, r[1].xy, r[2].xy); }
mat3 relevo_interpJetRegister(vec3 floatJet) { return relevo_jetPad3(floatJet); }
mat3 relevo_interpJetRegister(mat3x2 vec2Jet) { return relevo_jetPad3(vec2Jet); }

// Perlin noise, fBm, turbulence and ridged multifractal share one octave loop and one noise sample
// per octave (lib/fractal.glsl's relevo_perlinFractal). They run in a loop of their own, apart from
// the other instructions (phases, core/graph_program.cpp): drivers that run every branch of a SIMD
// group (llvmpipe masks branches; only a loop's back edge really jumps) then pay for a noise sample
// per octave, not per instruction.
// The parameter texels of such an instruction, packed by the lowering (packPerlinParams in
// core/graph_program.cpp): (frequency, amplitude, lacunarity, gain), then (noise's shift or the
// fractals' octaves in x, the ridge offset in w).
struct RelevoInterpPerlin {
    int rule;
    vec4 shiftOrOctaves;
    float frequency, amplitude, lacunarity, gain, ridge;
};
RelevoInterpPerlin relevo_interpPerlin(int op, int params) {
    int rule = op == RELEVO_OP_NOISE ? RELEVO_PERLIN_NOISE : op == RELEVO_OP_TURBULENCE ? RELEVO_PERLIN_TURBULENCE
             : op == RELEVO_OP_RIDGED_MULTIFRACTAL ? RELEVO_PERLIN_RIDGED : RELEVO_PERLIN_FBM;
    vec4 scales = relevo_interpParam(params, 0), shape = relevo_interpParam(params, 1);
    return RelevoInterpPerlin(rule, vec4(shape.xyz, 0.0), scales.x, scales.y, scales.z, scales.w, shape.w);
}
// Octaves 0 for an op outside the family (rule fBm), so a masked case runs no octaves; noise's rule
// runs its one octave whatever this says.
int relevo_interpPerlinOctaves(int op, RelevoInterpPerlin o) {
    bool fractal = op == RELEVO_OP_FBM || op == RELEVO_OP_TURBULENCE || op == RELEVO_OP_RIDGED_MULTIFRACTAL;
    return fractal ? int(o.shiftOrOctaves.x) : 0;
}
float relevo_interpNoise(int op, vec3 p, int params) {
    RelevoInterpPerlin o = relevo_interpPerlin(op, params);
    return relevo_perlinFractal(o.rule, p, o.frequency, o.amplitude, relevo_interpPerlinOctaves(op, o), o.lacunarity, o.gain, o.ridge,
                                o.shiftOrOctaves.xyz);
}
vec3 relevo_interpNoiseJet(int op, mat3 p, int params) {
    RelevoInterpPerlin o = relevo_interpPerlin(op, params);
    return relevo_perlinFractalJet(o.rule, p, o.frequency, o.amplitude, relevo_interpPerlinOctaves(op, o), o.lacunarity, o.gain, o.ridge,
                                   o.shiftOrOctaves.xyz);
}

// The cheap ALU nodes with several outputs or many parameters: output `o` of one, from its parameter
// texels (definition order; enums and ints arrive as floats).
float relevo_interpP(int p, int k) { return relevo_interpParam(p, k).x; }
vec3 relevo_interpMapRange(vec3 x, int p) {
    vec3 v;
    node_map_range(x, relevo_interpP(p, 0), relevo_interpP(p, 1), relevo_interpP(p, 2), relevo_interpP(p, 3), int(relevo_interpP(p, 4)),
                   relevo_interpP(p, 5), int(relevo_interpP(p, 6)), v);
    return v;
}
mat3 relevo_interpMapRangeJet(mat3 x, int p) {
    mat3 v;
    node_map_range_jet(x, relevo_interpP(p, 0), relevo_interpP(p, 1), relevo_interpP(p, 2), relevo_interpP(p, 3),
                       int(relevo_interpP(p, 4)), relevo_interpP(p, 5), int(relevo_interpP(p, 6)), v);
    return v;
}
#ifdef RELEVO_INTERP_PATTERNS
vec3 relevo_interpChecker(vec3 x, int p, int o) {
    vec3 c;
    float f;
    node_checker(x, relevo_interpP(p, 0), relevo_interpParam(p, 1).xyz, relevo_interpParam(p, 2).xyz, c, f);
    return o == 0 ? c : vec3(f, 0.0, 0.0);
}
mat3 relevo_interpCheckerJet(mat3 x, int p, int o) {
    mat3 c;
    vec3 f;
    node_checker_jet(x, relevo_interpP(p, 0), relevo_interpParam(p, 1).xyz, relevo_interpParam(p, 2).xyz, c, f);
    return o == 0 ? c : relevo_interpJetRegister(f);
}
mat3 relevo_interpBricksJet(mat3x2 uv, int p, int o) {
    mat3 c;
    vec3 f;
    node_bricks_jet(uv, relevo_interpP(p, 0), relevo_interpP(p, 1), relevo_interpP(p, 2), relevo_interpP(p, 3), relevo_interpP(p, 4),
                    relevo_interpP(p, 5), int(relevo_interpP(p, 6)), relevo_interpParam(p, 7).xyz, relevo_interpParam(p, 8).xyz,
                    relevo_interpParam(p, 9).xyz, c, f);
    return o == 0 ? c : relevo_interpJetRegister(f);
}
mat3 relevo_interpHexTilesJet(mat3x2 uv, int p, int o) {
    vec3 fac, distance, id;
    node_hex_tiles_jet(uv, relevo_interpP(p, 0), relevo_interpP(p, 1), relevo_interpP(p, 2), fac, distance, id);
    return relevo_interpJetRegister(o == 0 ? fac : o == 1 ? distance : id);
}
vec3 relevo_interpWaveJet(mat3 x, int p) {
    vec3 f;
    node_wave_jet(x, int(relevo_interpP(p, 0)), int(relevo_interpP(p, 1)), int(relevo_interpP(p, 2)), int(relevo_interpP(p, 3)),
                  relevo_interpP(p, 4), relevo_interpP(p, 5), f);
    return f;
}
#endif
#ifdef RELEVO_INTERP_RAMPS
// A colour ramp's texels: interpolation, stop count, then (position, colour) per stop; a float curve's:
// point count, then its points.
vec3 relevo_interpColorRamp(float t, int params, out vec3 slope) {
    float p[RELEVO_RAMP_SLOTS];
    vec3 c[RELEVO_RAMP_SLOTS];
    for (int i = 0; i < RELEVO_RAMP_SLOTS; ++i) {
        p[i] = relevo_interpParam(params, 2 + 2 * i).x;
        c[i] = relevo_interpParam(params, 3 + 2 * i).xyz;
    }
    return relevo_colorRamp(t, int(relevo_interpParam(params, 0).x), int(relevo_interpParam(params, 1).x), p, c, slope);
}
float relevo_interpFloatCurve(float x, int params, out float slope) {
    vec2 p[RELEVO_RAMP_SLOTS];
    for (int i = 0; i < RELEVO_RAMP_SLOTS; ++i) p[i] = relevo_interpParam(params, 1 + i).xy;
    return relevo_floatCurve(x, int(relevo_interpParam(params, 0).x), p, slope);
}
#endif
#if defined(RELEVO_INTERP_GRADIENT_NOISE) || defined(RELEVO_INTERP_CELLULAR)
// The fractal node (nodes/fractal.glsl's octaves) with its own loop: octaves 0 unless running (this
// instruction is a fractal), so the masked case costs other instructions no octaves. Each basis is
// compiled under its family; the lowering defines the family of the basis the graph chose.
vec3 relevo_interpFractalJet(mat3 p, int params, bool running) {
    int octaves = running ? int(relevo_interpParam(params, 2).x) : 0, basis = int(relevo_interpParam(params, 5).x);
    float lacunarity = relevo_interpParam(params, 3).x, gain = relevo_interpParam(params, 4).x;
    RelevoOctaveJets s = relevo_octaveJetsBegin(relevo_interpParam(params, 0).x, relevo_interpParam(params, 1).x);
    for (int i = 0; i < RELEVO_MAX_OCTAVES; ++i) {
        if (i >= octaves) break;
        vec3 q = p[0] * s.freq, gradient = vec3(0.0);
        float n = 0.0;
#ifdef RELEVO_INTERP_GRADIENT_NOISE
        if (basis == 0) n = relevo_simplex3(q, gradient);
        else if (basis == 1) n = relevo_valueNoiseGradient(q, gradient);
#endif
        relevo_fbmAdd(vec3(n, s.freq * dot(gradient, p[1]), s.freq * dot(gradient, p[2])), s);
        relevo_octaveAdvance(s, lacunarity, gain);
    }
    return s.sum;
}
#endif
#ifdef RELEVO_INTERP_CELLULAR
// The fractal over Voronoi F1 (relevo_voronoiF1 with jitter 1, octave by octave) as one loop over
// (octave, cell) pairs: a cell loop inside the octave loop inside the instruction loop made the
// interpreter's cellular variant take 21 s instead of 8 s to compile on llvmpipe.
vec3 relevo_interpFractalCellsJet(mat3 p, int params, bool running) {
    int octaves = running ? clamp(int(relevo_interpParam(params, 2).x), 0, RELEVO_MAX_OCTAVES) : 0;
    float lacunarity = relevo_interpParam(params, 3).x, gain = relevo_interpParam(params, 4).x;
    RelevoOctaveJets s = relevo_octaveJetsBegin(relevo_interpParam(params, 0).x, relevo_interpParam(params, 1).x);
    ivec3 c = ivec3(0);
    vec3 f = vec3(0.0), nearest = vec3(0.0);
    float best = RELEVO_VORONOI_FAR;
    for (int k = 0; k < octaves * 27; ++k) {
        int i = k % 27;
        if (i == 0) {
            vec3 q = p[0] * s.freq, cell = floor(q);
            c = ivec3(cell) & 255;
            f = q - cell;
            best = RELEVO_VORONOI_FAR;
        }
        ivec3 o = ivec3(i % 3 - 1, (i / 3) % 3 - 1, i / 9 - 1);
        vec3 d = vec3(o) + 1.0 * relevo_voronoiOffset(relevo_hash3(c + o)) - f;
        float d2 = dot(d, d);
        if (d2 < best) {
            best = d2;
            nearest = d;
        }
        if (i == 26) {
            vec3 gradient = relevo_voronoiGradient(nearest, 0);
            relevo_fbmAdd(vec3(sqrt(best), s.freq * dot(gradient, p[1]), s.freq * dot(gradient, p[2])), s);
            relevo_octaveAdvance(s, lacunarity, gain);
        }
    }
    return s.sum;
}
#endif
#if defined(RELEVO_INTERP_GRADIENT_NOISE) || defined(RELEVO_INTERP_CELLULAR)
// The fractal's case: the lowering enabled the family of its basis (2: Voronoi F1, cellular).
vec3 relevo_interpFractalAnyJet(mat3 p, int params, bool running) {
    bool cells = int(relevo_interpParam(params, 5).x) == 2;
    vec3 sum = relevo_interpFractalJet(p, params, running && !cells);
#ifdef RELEVO_INTERP_CELLULAR
    if (cells) sum = relevo_interpFractalCellsJet(p, params, running);
#endif
    return sum;
}
float relevo_interpFractal(vec3 p, int params, bool running) { return relevo_interpFractalAnyJet(relevo_jetConstant(p), params, running).x; }
#endif

// An entry that is one constant (GraphProgram::constantBaseColor): that instruction's parameter,
// read without a pass of the interpreter, which a driver that runs every branch (llvmpipe) would
// run in full — its noise and ALU loops once each, masked — at every pixel for a fixed colour.
vec3 relevo_interpConstantEntry(int entry) {
    return relevo_interpPreloadValue(texelFetch(u_interpCode, relevo_interpPreloads(entry).x));
}

// An instruction's second parameter texel, fetched only where a compiled case reads it: the core's
// cases read one at most, and llvmpipe pays for every fetch at every instruction.
#if defined(RELEVO_INTERP_ARITHMETIC) || defined(RELEVO_INTERP_SHAPING) || defined(RELEVO_INTERP_VECTORS) || \
    defined(RELEVO_INTERP_IMAGES) || defined(RELEVO_INTERP_PATTERNS) || defined(RELEVO_INTERP_RAMPS) || \
    defined(RELEVO_INTERP_GRADIENT_NOISE) || defined(RELEVO_INTERP_CELLULAR)
#define RELEVO_INTERP_SECOND_PARAM(p) relevo_interpParam(p, 1)
#else
#define RELEVO_INTERP_SECOND_PARAM(p) vec4(0.0)
#endif

#ifdef RELEVO_INTERP_FLOAT_VALUES
#pragma relevo include "interpreter/float_interpreter.glsl"
#else
// Runs one entry at a surface point and returns its result register, padded.
vec3 relevo_interpret(int entry, vec3 posObject, vec2 uv, vec3 normalObject) {
    ivec4 header = relevo_interpEntry(entry);
    vec3 r[RELEVO_INTERPRETER_REGISTERS];
    r[0] = posObject;
    r[1] = vec3(uv, 0.0);
    r[2] = normalObject;
    ivec2 preloads = relevo_interpPreloads(entry);
    for (int k = 0; k < preloads.y; ++k) {  // the constants, without a pass of the switch
        ivec4 c = texelFetch(u_interpCode, preloads.x + k);
        vec3 v = relevo_interpPreloadValue(c);
        RELEVO_INTERP_TRACE(c.z, v);
        r[relevo_interpRegister(c.x)] = v;
    }
    for (int phase = 0; phase < header.y; ++phase) {
        ivec4 batches = relevo_interpPhase(header, phase);
        for (int k = 0; k < batches.y; ++k) {  // Perlin noise and the fractal sums
            ivec4 ins = texelFetch(u_interpCode, batches.x + 2 * k);
            ivec4 args = texelFetch(u_interpCode, batches.x + 2 * k + 1);
            vec3 v = vec3(relevo_interpNoise(ins.x, r[relevo_interpRegister(args.x)], ins.z), 0.0, 0.0);
            RELEVO_INTERP_TRACE(args.w, v);
            r[relevo_interpRegister(ins.y)] = v;
        }
        for (int k = 0; k < batches.w; ++k) {  // everything else
            ivec4 ins = texelFetch(u_interpCode, batches.z + 2 * k);  // op, output, params, aux
            ivec4 args = texelFetch(u_interpCode, batches.z + 2 * k + 1);
            vec3 x = r[relevo_interpRegister(args.x)], y = r[relevo_interpRegister(args.y)], z = r[relevo_interpRegister(args.z)];
            int p = ins.z;
            vec4 p0 = relevo_interpParam(p, 0), p1 = RELEVO_INTERP_SECOND_PARAM(p);
            vec3 v = vec3(0.0);
            float f = 0.0;
            switch (ins.x) {
                case RELEVO_OP_ADD: node_add(x, y, v); break;
                case RELEVO_OP_COLOR: node_color(p0.xyz, v); break;
                case RELEVO_OP_CONSTANT: node_constant(p0.x, f); v.x = f; break;
                case RELEVO_OP_CONSTANT_VEC3: node_constant_vec3(p0.xyz, v); break;
                case RELEVO_OP_MAX: node_max(x, y, v); break;
                case RELEVO_OP_MIN: node_min(x, y, v); break;
                case RELEVO_OP_MULTIPLY: node_multiply(x, y, v); break;
                case RELEVO_OP_SPLIT: v.x = x[clamp(ins.w, 0, 2)]; break;
                case RELEVO_OP_STRIPES: node_stripes(x.x, p0.x, f); v.x = f; break;
                case RELEVO_OP_SUBTRACT: node_subtract(x, y, v); break;
                case RELEVO_OP_SPLAT: v = vec3(x.x); break;
#ifdef RELEVO_INTERP_ARITHMETIC
                case RELEVO_OP_PARAMETER: node_parameter(p0.x, p1.x, relevo_interpParam(p, 2).x, f); v.x = f; break;
                case RELEVO_OP_ABS: node_abs(x, v); break;
                case RELEVO_OP_CLAMP: node_clamp(x, p0.x, p1.x, v); break;
                case RELEVO_OP_COMBINE: node_combine(x.x, y.x, z.x, v); break;
                case RELEVO_OP_DIVIDE: node_divide(x, y, v); break;
                case RELEVO_OP_MIX: node_mix(x, y, z, v); break;
#endif
#ifdef RELEVO_INTERP_SHAPING
                case RELEVO_OP_POW: node_pow(x, p0.x, v); break;
                case RELEVO_OP_REMAP:
                    node_remap(x, p0.x, p1.x, relevo_interpParam(p, 2).x, relevo_interpParam(p, 3).x, v);
                    break;
                case RELEVO_OP_SIN: node_sin(x, v); break;
                case RELEVO_OP_SMOOTHSTEP: node_smoothstep(x, p0.x, p1.x, v); break;
                case RELEVO_OP_STEP: node_step(x, p0.x, v); break;
                case RELEVO_OP_FRACT: node_fract(x, v); break;
                case RELEVO_OP_FLOOR: node_floor(x, v); break;
                case RELEVO_OP_MODULO: node_modulo(x, p0.x, v); break;
                case RELEVO_OP_TERRACE: node_terrace(x, int(p0.x), p1.x, v); break;
                case RELEVO_OP_MAP_RANGE: v = relevo_interpMapRange(x, p); break;
#endif
#ifdef RELEVO_INTERP_VECTORS
                case RELEVO_OP_TRANSFORM: node_transform(x, p0.xyz, p1.xyz, v); break;
                case RELEVO_OP_DOT_PRODUCT: node_dot_product(x, y, f); v.x = f; break;
                case RELEVO_OP_CROSS_PRODUCT: node_cross_product(x, y, v); break;
                case RELEVO_OP_LENGTH: node_length(x, f); v.x = f; break;
                case RELEVO_OP_DISTANCE: node_distance(x, y, f); v.x = f; break;
                case RELEVO_OP_NORMALIZE: node_normalize(x, v); break;
                case RELEVO_OP_VECTOR_SCALE: node_vector_scale(x, y.x, v); break;
                case RELEVO_OP_VECTOR_ROTATE: node_vector_rotate(x, y, z.x, p0.xyz, v); break;
#endif
#ifdef RELEVO_INTERP_IMAGES
                case RELEVO_OP_IMAGE_HEIGHT:
                    node_image_height(x.xy, p0.xy, int(p1.x), u_interpImages[clamp(ins.w, 0, RELEVO_INTERPRETER_IMAGES - 1)], f);
                    v.x = f;
                    break;
#endif
#ifdef RELEVO_INTERP_PATTERNS
                case RELEVO_OP_CHECKER: v = relevo_interpChecker(x, p, ins.w); break;
                case RELEVO_OP_BRICKS: v = relevo_interpBricksJet(relevo_jetConstant(x.xy), p, ins.w)[0]; break;
                case RELEVO_OP_HEX_TILES: v = relevo_interpHexTilesJet(relevo_jetConstant(x.xy), p, ins.w)[0]; break;
                case RELEVO_OP_WAVE: v.x = relevo_interpWaveJet(relevo_jetConstant(x), p).x; break;
                case RELEVO_OP_GRADIENT_TEXTURE: node_gradient_texture(x, int(p0.x), f); v.x = f; break;
                case RELEVO_OP_MIX_COLOR: node_mix_color(x.x, y, z, int(p0.x), int(p1.x), int(relevo_interpP(p, 2)), v); break;
                case RELEVO_OP_HSV: node_hsv(x, y.x, p0.x, p1.x, relevo_interpP(p, 2), v); break;
#endif
#ifdef RELEVO_INTERP_RAMPS
                case RELEVO_OP_COLOR_RAMP: {
                    vec3 slope;
                    v = relevo_interpColorRamp(x.x, p, slope);
                    break;
                }
                case RELEVO_OP_FLOAT_CURVE: {
                    float slope;
                    v.x = relevo_interpFloatCurve(x.x, p, slope);
                    break;
                }
#endif
#ifdef RELEVO_INTERP_GRADIENT_NOISE
                case RELEVO_OP_VALUE_NOISE: node_value_noise(x, p0.x, p1.x, relevo_interpParam(p, 2).xyz, f); v.x = f; break;
                case RELEVO_OP_VALUE_NOISE_2D: node_value_noise_2d(x.xy, p0.x, p1.x, relevo_interpParam(p, 2).xy, f); v.x = f; break;
                case RELEVO_OP_SIMPLEX: node_simplex(x, p0.x, p1.x, relevo_interpParam(p, 2).xyz, f); v.x = f; break;
                case RELEVO_OP_SIMPLEX_2D: node_simplex_2d(x.xy, p0.x, p1.x, relevo_interpParam(p, 2).xy, f); v.x = f; break;
                case RELEVO_OP_DOMAIN_WARP:
                    node_domain_warp(x, p0.x, p1.x, ins.x == RELEVO_OP_DOMAIN_WARP ? int(relevo_interpParam(p, 2).x) : 0, v);
                    break;
#endif
#if defined(RELEVO_INTERP_GRADIENT_NOISE) || defined(RELEVO_INTERP_CELLULAR)
                case RELEVO_OP_FRACTAL: v.x = relevo_interpFractal(x, p, ins.x == RELEVO_OP_FRACTAL); break;
#endif
#ifdef RELEVO_INTERP_CELLULAR
                case RELEVO_OP_VORONOI:
                case RELEVO_OP_VORONOI_2D: {  // aux: output 0 the distance, 1 the colour
                    bool planar = ins.x == RELEVO_OP_VORONOI_2D;
                    int feature = int(relevo_interpParam(p, 2).x);
                    int passes = ins.x == RELEVO_OP_VORONOI || planar ? relevo_voronoiPasses(feature) : 0;
                    vec3 gradient, color;
                    f = relevo_voronoi(planar ? vec3(x.xy * p0.x, 0.0) : x * p0.x, planar, p1.x, feature,
                                       int(relevo_interpParam(p, 3).x), passes, gradient, color);
                    v = ins.w == 1 ? color : vec3(f, 0.0, 0.0);
                    break;
                }
#endif
                default: break;
            }
            RELEVO_INTERP_TRACE(args.w, v);
            r[relevo_interpRegister(ins.y)] = v;
        }
    }
    return relevo_interpPad(r[header.z], header.w);
}

// The same with jets of the surface point: every value with its derivatives along two tangents.
mat3 relevo_interpretJet(int entry, mat3 posObject, mat3x2 uv, mat3 normalObject) {
    ivec4 header = relevo_interpEntry(entry);
    mat3 r[RELEVO_INTERPRETER_REGISTERS];
    r[0] = posObject;
    r[1] = relevo_interpJetRegister(uv);
    r[2] = normalObject;
    ivec2 preloads = relevo_interpPreloads(entry);
    for (int k = 0; k < preloads.y; ++k) {
        ivec4 c = texelFetch(u_interpCode, preloads.x + k);
        r[relevo_interpRegister(c.x)] = relevo_jetConstant(relevo_interpPreloadValue(c));
    }
    for (int phase = 0; phase < header.y; ++phase) {
        ivec4 batches = relevo_interpPhase(header, phase);
        for (int k = 0; k < batches.y; ++k) {
            ivec4 ins = texelFetch(u_interpCode, batches.x + 2 * k);
            mat3 x = r[relevo_interpRegister(texelFetch(u_interpCode, batches.x + 2 * k + 1).x)];
            r[relevo_interpRegister(ins.y)] = relevo_interpJetRegister(relevo_interpNoiseJet(ins.x, x, ins.z));
        }
        for (int k = 0; k < batches.w; ++k) {
            ivec4 ins = texelFetch(u_interpCode, batches.z + 2 * k);
            ivec4 args = texelFetch(u_interpCode, batches.z + 2 * k + 1);
            mat3 x = r[relevo_interpRegister(args.x)], y = r[relevo_interpRegister(args.y)], z = r[relevo_interpRegister(args.z)];
            int p = ins.z;
            vec4 p0 = relevo_interpParam(p, 0), p1 = RELEVO_INTERP_SECOND_PARAM(p);
            mat3 v = mat3(0.0);
            vec3 f = vec3(0.0);
            bool scalar = false;  // the result is a float jet in f
            switch (ins.x) {
                case RELEVO_OP_ADD: node_add_jet(x, y, v); break;
                case RELEVO_OP_COLOR: node_color_jet(p0.xyz, v); break;
                case RELEVO_OP_CONSTANT: node_constant_jet(p0.x, f); scalar = true; break;
                case RELEVO_OP_CONSTANT_VEC3: node_constant_vec3_jet(p0.xyz, v); break;
                case RELEVO_OP_MAX: node_max_jet(x, y, v); break;
                case RELEVO_OP_MIN: node_min_jet(x, y, v); break;
                case RELEVO_OP_MULTIPLY: node_multiply_jet(x, y, v); break;
                case RELEVO_OP_SPLIT: f = relevo_jetComponent(x, clamp(ins.w, 0, 2)); scalar = true; break;
                case RELEVO_OP_STRIPES: node_stripes_jet(relevo_interpFloatJet(x), p0.x, f); scalar = true; break;
                case RELEVO_OP_SUBTRACT: node_subtract_jet(x, y, v); break;
                case RELEVO_OP_SPLAT: v = relevo_jetSplat3(relevo_interpFloatJet(x)); break;
#ifdef RELEVO_INTERP_ARITHMETIC
                case RELEVO_OP_PARAMETER:
                    node_parameter_jet(p0.x, p1.x, relevo_interpParam(p, 2).x, f);
                    scalar = true;
                    break;
                case RELEVO_OP_ABS: node_abs_jet(x, v); break;
                case RELEVO_OP_CLAMP: node_clamp_jet(x, p0.x, p1.x, v); break;
                case RELEVO_OP_COMBINE:
                    node_combine_jet(relevo_interpFloatJet(x), relevo_interpFloatJet(y), relevo_interpFloatJet(z), v);
                    break;
                case RELEVO_OP_DIVIDE: node_divide_jet(x, y, v); break;
                case RELEVO_OP_MIX: node_mix_jet(x, y, z, v); break;
#endif
#ifdef RELEVO_INTERP_SHAPING
                case RELEVO_OP_POW: node_pow_jet(x, p0.x, v); break;
                case RELEVO_OP_REMAP:
                    node_remap_jet(x, p0.x, p1.x, relevo_interpParam(p, 2).x, relevo_interpParam(p, 3).x, v);
                    break;
                case RELEVO_OP_SIN: node_sin_jet(x, v); break;
                case RELEVO_OP_SMOOTHSTEP: node_smoothstep_jet(x, p0.x, p1.x, v); break;
                case RELEVO_OP_STEP: node_step_jet(x, p0.x, v); break;
                case RELEVO_OP_FRACT: node_fract_jet(x, v); break;
                case RELEVO_OP_FLOOR: node_floor_jet(x, v); break;
                case RELEVO_OP_MODULO: node_modulo_jet(x, p0.x, v); break;
                case RELEVO_OP_TERRACE: node_terrace_jet(x, int(p0.x), p1.x, v); break;
                case RELEVO_OP_MAP_RANGE: v = relevo_interpMapRangeJet(x, p); break;
#endif
#ifdef RELEVO_INTERP_VECTORS
                case RELEVO_OP_TRANSFORM: node_transform_jet(x, p0.xyz, p1.xyz, v); break;
                case RELEVO_OP_DOT_PRODUCT: node_dot_product_jet(x, y, f); scalar = true; break;
                case RELEVO_OP_CROSS_PRODUCT: node_cross_product_jet(x, y, v); break;
                case RELEVO_OP_LENGTH: node_length_jet(x, f); scalar = true; break;
                case RELEVO_OP_DISTANCE: node_distance_jet(x, y, f); scalar = true; break;
                case RELEVO_OP_NORMALIZE: node_normalize_jet(x, v); break;
                case RELEVO_OP_VECTOR_SCALE: node_vector_scale_jet(x, relevo_interpFloatJet(y), v); break;
                case RELEVO_OP_VECTOR_ROTATE: node_vector_rotate_jet(x, y, relevo_interpFloatJet(z), p0.xyz, v); break;
#endif
#ifdef RELEVO_INTERP_IMAGES
                case RELEVO_OP_IMAGE_HEIGHT:
                    node_image_height_jet(relevo_interpVec2Jet(x), p0.xy, int(p1.x),
                                          u_interpImages[clamp(ins.w, 0, RELEVO_INTERPRETER_IMAGES - 1)], f);
                    scalar = true;
                    break;
#endif
#ifdef RELEVO_INTERP_PATTERNS
                case RELEVO_OP_CHECKER: v = relevo_interpCheckerJet(x, p, ins.w); break;
                case RELEVO_OP_BRICKS: v = relevo_interpBricksJet(relevo_interpVec2Jet(x), p, ins.w); break;
                case RELEVO_OP_HEX_TILES: v = relevo_interpHexTilesJet(relevo_interpVec2Jet(x), p, ins.w); break;
                case RELEVO_OP_WAVE: f = relevo_interpWaveJet(x, p); scalar = true; break;
                case RELEVO_OP_GRADIENT_TEXTURE: node_gradient_texture_jet(x, int(p0.x), f); scalar = true; break;
                case RELEVO_OP_MIX_COLOR:
                    node_mix_color_jet(relevo_interpFloatJet(x), y, z, int(p0.x), int(p1.x), int(relevo_interpP(p, 2)), v);
                    break;
                case RELEVO_OP_HSV: node_hsv_jet(x, relevo_interpFloatJet(y), p0.x, p1.x, relevo_interpP(p, 2), v); break;
#endif
#ifdef RELEVO_INTERP_RAMPS
                case RELEVO_OP_COLOR_RAMP: {
                    vec3 slope;
                    vec3 color = relevo_interpColorRamp(x[0].x, p, slope);
                    v = mat3(color, slope * x[1].x, slope * x[2].x);
                    break;
                }
                case RELEVO_OP_FLOAT_CURVE: {
                    float slope;
                    f = relevo_jetChain(relevo_interpFloatJet(x), relevo_interpFloatCurve(x[0].x, p, slope), slope);
                    scalar = true;
                    break;
                }
#endif
#ifdef RELEVO_INTERP_GRADIENT_NOISE
                case RELEVO_OP_VALUE_NOISE: node_value_noise_jet(x, p0.x, p1.x, relevo_interpParam(p, 2).xyz, f); scalar = true; break;
                case RELEVO_OP_VALUE_NOISE_2D:
                    node_value_noise_2d_jet(relevo_interpVec2Jet(x), p0.x, p1.x, relevo_interpParam(p, 2).xy, f);
                    scalar = true;
                    break;
                case RELEVO_OP_SIMPLEX: node_simplex_jet(x, p0.x, p1.x, relevo_interpParam(p, 2).xyz, f); scalar = true; break;
                case RELEVO_OP_SIMPLEX_2D:
                    node_simplex_2d_jet(relevo_interpVec2Jet(x), p0.x, p1.x, relevo_interpParam(p, 2).xy, f);
                    scalar = true;
                    break;
                case RELEVO_OP_DOMAIN_WARP:
                    node_domain_warp_jet(x, p0.x, p1.x, ins.x == RELEVO_OP_DOMAIN_WARP ? int(relevo_interpParam(p, 2).x) : 0, v);
                    break;
#endif
#if defined(RELEVO_INTERP_GRADIENT_NOISE) || defined(RELEVO_INTERP_CELLULAR)
                case RELEVO_OP_FRACTAL: f = relevo_interpFractalAnyJet(x, p, ins.x == RELEVO_OP_FRACTAL); scalar = true; break;
#endif
#ifdef RELEVO_INTERP_CELLULAR
                case RELEVO_OP_VORONOI:
                case RELEVO_OP_VORONOI_2D: {
                    bool planar = ins.x == RELEVO_OP_VORONOI_2D;
                    int feature = int(relevo_interpParam(p, 2).x);
                    int passes = ins.x == RELEVO_OP_VORONOI || planar ? relevo_voronoiPasses(feature) : 0;
                    vec3 gradient, color;
                    float d = relevo_voronoi(planar ? vec3(x[0].xy * p0.x, 0.0) : x[0] * p0.x, planar, p1.x, feature,
                                             int(relevo_interpParam(p, 3).x), passes, gradient, color);
                    if (ins.w == 1) {
                        v = relevo_jetConstant(color);
                    } else {
                        // distance' = scale · ∇distance · p' (a vec2 point's third lanes are 0).
                        f = vec3(d, p0.x * dot(gradient, x[1]), p0.x * dot(gradient, x[2]));
                        scalar = true;
                    }
                    break;
                }
#endif
                default: break;
            }
            r[relevo_interpRegister(ins.y)] = scalar ? relevo_interpJetRegister(f) : v;
        }
    }
    return relevo_interpPad(r[header.z], header.w);
}

#endif  // RELEVO_INTERP_FLOAT_VALUES

#endif  // RELEVO_INTERPRETER_GLSL
