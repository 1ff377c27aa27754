// The interpreter's loops for float programs (GraphProgram::floatValues, RELEVO_INTERP_FLOAT_VALUES):
// every instruction is a float op of the core or of the Perlin family, every value a float but the
// surface point's. Their registers are then variables, not a dynamically indexed array: float
// values in registers 3..10 (RELEVO_INTERP_FLOAT_REGISTERS of them), the surface point in 0..2, each
// read and written through a loop of constant trip count that the compiler unrolls into selects.
// llvmpipe turns every access to an array through an index it cannot know into a gather or scatter
// over the SIMD lanes, each lane apart — the cost of the generic interpreter's instructions. An input
// may also be the previous instruction's result in the same loop (the accumulator) or lane k of the
// instruction's parameter texel, and a negative output register is not stored (core/graph_program.h,
// kInterpAccumulator). Included by interpreter/interpreter.glsl, after its helpers.
#ifndef RELEVO_INTERPRETER_FLOAT_GLSL
#define RELEVO_INTERPRETER_FLOAT_GLSL

const int RELEVO_INTERP_FLOAT_REGISTERS = 8;  // kInterpreterFloatRegisters
const int RELEVO_INTERP_ACCUMULATOR = -1;     // kInterpAccumulator
const int RELEVO_INTERP_IMMEDIATE = -2;       // kInterpImmediate: any input neither a register nor the accumulator reads it

// file[i] into value, file[i] = value; nothing where i is out of range (bad buffer contents). Selects,
// not branches: a masked branch costs llvmpipe more than the select it guards. Arguments are
// evaluated once per register: pass variables.
#define RELEVO_INTERP_READ(file, size, i, value) \
    for (int j_ = 0; j_ < (size); ++j_) value = j_ == (i) ? file[j_] : value
#define RELEVO_INTERP_WRITE(file, size, i, value) \
    for (int j_ = 0; j_ < (size); ++j_) file[j_] = j_ == (i) ? (value) : file[j_]

// Split reads its component (aux) of a surface register; every other op reads float registers.
int relevo_interpSplitLane(ivec4 ins) { return clamp(ins.w, 0, 2); }

vec3 relevo_interpret(int entry, vec3 posObject, vec2 uv, vec3 normalObject) {
    ivec4 header = relevo_interpEntry(entry);
    vec3 surface[3] = vec3[3](posObject, vec3(uv, 0.0), normalObject);
    float f[RELEVO_INTERP_FLOAT_REGISTERS];
    for (int j = 0; j < RELEVO_INTERP_FLOAT_REGISTERS; ++j) f[j] = 0.0;
    ivec2 preloads = relevo_interpPreloads(entry);
    for (int k = 0; k < preloads.y; ++k) {
        ivec4 c = texelFetch(u_interpCode, preloads.x + k);
        float v = relevo_interpPreloadValue(c).x;
        RELEVO_INTERP_TRACE(c.z, vec3(v, 0.0, 0.0));
        RELEVO_INTERP_WRITE(f, RELEVO_INTERP_FLOAT_REGISTERS, c.x - 3, v);
    }
    for (int phase = 0; phase < header.y; ++phase) {
        ivec4 batches = relevo_interpPhase(header, phase);
        for (int k = 0; k < batches.y; ++k) {  // Perlin noise and the fractal sums
            ivec4 ins = texelFetch(u_interpCode, batches.x + 2 * k);
            ivec4 args = texelFetch(u_interpCode, batches.x + 2 * k + 1);
            vec3 x = vec3(0.0);
            RELEVO_INTERP_READ(surface, 3, args.x, x);
            float v = relevo_interpNoise(ins.x, x, ins.z);
            RELEVO_INTERP_TRACE(args.w, vec3(v, 0.0, 0.0));
            RELEVO_INTERP_WRITE(f, RELEVO_INTERP_FLOAT_REGISTERS, ins.y - 3, v);
        }
        float accumulator = 0.0;
        for (int k = 0; k < batches.w; ++k) {  // float ops of the core
            ivec4 ins = texelFetch(u_interpCode, batches.z + 2 * k);
            ivec4 args = texelFetch(u_interpCode, batches.z + 2 * k + 1);
            vec4 p0 = relevo_interpParam(ins.z, 0);
            float x = args.x == RELEVO_INTERP_ACCUMULATOR ? accumulator : p0.x;
            float y = args.y == RELEVO_INTERP_ACCUMULATOR ? accumulator : p0.y;
            vec3 point = vec3(0.0);
            RELEVO_INTERP_READ(surface, 3, args.x, point);
            RELEVO_INTERP_READ(f, RELEVO_INTERP_FLOAT_REGISTERS, args.x - 3, x);
            RELEVO_INTERP_READ(f, RELEVO_INTERP_FLOAT_REGISTERS, args.y - 3, y);
            float v = 0.0;
            switch (ins.x) {
                case RELEVO_OP_ADD: node_add(x, y, v); break;
                case RELEVO_OP_CONSTANT: node_constant(p0.x, v); break;
                case RELEVO_OP_MAX: node_max(x, y, v); break;
                case RELEVO_OP_MIN: node_min(x, y, v); break;
                case RELEVO_OP_MULTIPLY: node_multiply(x, y, v); break;
                case RELEVO_OP_SPLIT: v = point[relevo_interpSplitLane(ins)]; break;
                case RELEVO_OP_STRIPES: node_stripes(x, p0.x, v); break;
                case RELEVO_OP_SUBTRACT: node_subtract(x, y, v); break;
                default: break;
            }
            RELEVO_INTERP_TRACE(args.w, vec3(v, 0.0, 0.0));
            RELEVO_INTERP_WRITE(f, RELEVO_INTERP_FLOAT_REGISTERS, ins.y - 3, v);
            accumulator = v;
        }
    }
    vec3 result = vec3(0.0);
    RELEVO_INTERP_READ(surface, 3, header.z, result);
    RELEVO_INTERP_READ(f, RELEVO_INTERP_FLOAT_REGISTERS, header.z - 3, result.x);
    return relevo_interpPad(result, header.w);
}

// The same with jets: float values as float jets (value, d1, d2), the surface point as mat3 jets.
mat3 relevo_interpretJet(int entry, mat3 posObject, mat3x2 uv, mat3 normalObject) {
    ivec4 header = relevo_interpEntry(entry);
    mat3 surface[3] = mat3[3](posObject, relevo_interpJetRegister(uv), normalObject);
    vec3 f[RELEVO_INTERP_FLOAT_REGISTERS];
    for (int j = 0; j < RELEVO_INTERP_FLOAT_REGISTERS; ++j) f[j] = vec3(0.0);
    ivec2 preloads = relevo_interpPreloads(entry);
    for (int k = 0; k < preloads.y; ++k) {
        ivec4 c = texelFetch(u_interpCode, preloads.x + k);
        vec3 v = relevo_jetConstant(relevo_interpPreloadValue(c).x);
        RELEVO_INTERP_WRITE(f, RELEVO_INTERP_FLOAT_REGISTERS, c.x - 3, v);
    }
    for (int phase = 0; phase < header.y; ++phase) {
        ivec4 batches = relevo_interpPhase(header, phase);
        for (int k = 0; k < batches.y; ++k) {
            ivec4 ins = texelFetch(u_interpCode, batches.x + 2 * k);
            mat3 x = mat3(0.0);
            int source = texelFetch(u_interpCode, batches.x + 2 * k + 1).x;
            RELEVO_INTERP_READ(surface, 3, source, x);
            vec3 v = relevo_interpNoiseJet(ins.x, x, ins.z);
            RELEVO_INTERP_WRITE(f, RELEVO_INTERP_FLOAT_REGISTERS, ins.y - 3, v);
        }
        vec3 accumulator = vec3(0.0);
        for (int k = 0; k < batches.w; ++k) {
            ivec4 ins = texelFetch(u_interpCode, batches.z + 2 * k);
            ivec4 args = texelFetch(u_interpCode, batches.z + 2 * k + 1);
            vec4 p0 = relevo_interpParam(ins.z, 0);
            vec3 x = args.x == RELEVO_INTERP_ACCUMULATOR ? accumulator : relevo_jetConstant(p0.x);
            vec3 y = args.y == RELEVO_INTERP_ACCUMULATOR ? accumulator : relevo_jetConstant(p0.y);
            mat3 point = mat3(0.0);
            RELEVO_INTERP_READ(surface, 3, args.x, point);
            RELEVO_INTERP_READ(f, RELEVO_INTERP_FLOAT_REGISTERS, args.x - 3, x);
            RELEVO_INTERP_READ(f, RELEVO_INTERP_FLOAT_REGISTERS, args.y - 3, y);
            vec3 v = vec3(0.0);
            switch (ins.x) {
                case RELEVO_OP_ADD: node_add_jet(x, y, v); break;
                case RELEVO_OP_CONSTANT: node_constant_jet(p0.x, v); break;
                case RELEVO_OP_MAX: node_max_jet(x, y, v); break;
                case RELEVO_OP_MIN: node_min_jet(x, y, v); break;
                case RELEVO_OP_MULTIPLY: node_multiply_jet(x, y, v); break;
                case RELEVO_OP_SPLIT: v = relevo_jetComponent(point, relevo_interpSplitLane(ins)); break;
                case RELEVO_OP_STRIPES: node_stripes_jet(x, p0.x, v); break;
                case RELEVO_OP_SUBTRACT: node_subtract_jet(x, y, v); break;
                default: break;
            }
            RELEVO_INTERP_WRITE(f, RELEVO_INTERP_FLOAT_REGISTERS, ins.y - 3, v);
            accumulator = v;
        }
    }
    mat3 result = mat3(0.0);
    RELEVO_INTERP_READ(surface, 3, header.z, result);
    vec3 value = relevo_interpFloatJet(result);
    RELEVO_INTERP_READ(f, RELEVO_INTERP_FLOAT_REGISTERS, header.z - 3, value);
    return header.w == 1 ? relevo_interpJetRegister(value) : relevo_interpPad(result, header.w);
}

#endif  // RELEVO_INTERPRETER_FLOAT_GLSL
