// Lowering for the graph interpreter: post-order from each entry's root, virtual values, then a
// linear scan that reuses a register once its value's last reader has run.
#include "core/graph_program.h"

#include <algorithm>
#include <utility>
#include <array>
#include <map>
#include <optional>
#include <set>

#include "core/glsl_syntax.h"

namespace relevo {
namespace {

constexpr std::array<std::string_view, 57> kOps = {
    "abs",    "add",   "clamp", "color",     "combine", "constant", "constant_vec3", "divide",
    "fbm",    "image_height", "max", "min", "mix", "multiply", "noise", "parameter",
    "pow",    "remap", "ridged_multifractal", "sin", "split", "stripes", "subtract", "transform",
    "turbulence", kSplatOp,
    // Cheap ALU nodes (core/nodes/shaping_nodes.cpp, vector_math_nodes.cpp, pattern_nodes.cpp, color_nodes.cpp).
    "smoothstep", "step", "fract", "floor", "modulo", "terrace", "map_range", "dot_product", "cross_product",
    "length", "distance", "normalize", "vector_scale", "vector_rotate", "checker", "bricks", "hex_tiles",
    "wave", "gradient_texture", "mix_color", "hsv",
    // Ramps (interpreter.glsl: RELEVO_INTERP_RAMPS).
    "color_ramp", "float_curve",
    // Noise bases (core/nodes/gradient_noise_nodes.cpp, cellular_nodes.cpp): their cases are compiled
    // only into programs whose graph uses their family (GraphProgram::families).
    "value_noise", "value_noise_2d", "simplex", "simplex_2d", "fractal", "domain_warp", "voronoi", "voronoi_2d"};

// The surface registers the nodes and fallbacks that read the surface point stand for.
constexpr int kPosition = 0, kUv = 1, kNormal = 2;

struct Instruction {
    int op = 0;
    int params = 0;  // first parameter texel
    int aux = 0;     // nodes with several outputs (split …): which one; image nodes: the image slot
    std::array<int, 3> inputs{-1, -1, -1};  // values
    int output = -1;                        // value
    int trace = -1;                         // trace slot
    bool floatCore = false;                 // a float op of the core (GraphProgram::floatValues)
};

// A value is a surface register (0..2) or an instruction's output (kFirstValue + index).
constexpr int kFirstValue = kInterpreterSurfaceRegisters;

class Lowering {
public:
    Lowering(const Graph& g, const ValidatedGraph& v, GraphProgram& p) : graph_(g), validated_(v), program_(p) {}

    // The value of an input pin of a node: what is linked into it, or its fallback.
    int input(const Node& node, const PinDef& pin) {
        const PinType to = validated_.pinType(node, pin);
        if (auto src = validated_.sourceOf.find({node.id, pin.name}); src != validated_.sourceOf.end()) {
            const Node& from = *graph_.findNode(src->second.node);
            const NodeDef& fromDef = *findNodeDef(from.type);
            const int o = fromDef.outputIndex(src->second.pin);
            return convert(output(from, o), validated_.pinType(from, fromDef.outputs[static_cast<std::size_t>(o)]), to);
        }
        switch (pin.fallback) {
            case InputDefault::Position: return convert(kPosition, PinType::Vec3, to);
            case InputDefault::Normal: return convert(kNormal, PinType::Vec3, to);
            case InputDefault::Uv: return convert(kUv, PinType::Vec2, to);
            case InputDefault::Constant:
            case InputDefault::Required: break;
        }
        return constant(pin.valueParam >= 0 ? graph_.param(node, pin.name).number : pin.constant);
    }

    // The value of output o of a node, lowering the node (once per entry) if needed.
    int output(const Node& node, int o) {
        if (node.type == "position") return kPosition;
        if (node.type == "uv") return kUv;
        if (node.type == "normal") return kNormal;
        if (node.type == "reroute") return input(node, findNodeDef(node.type)->inputs.front());  // no instruction: its input's value
        const auto key = std::make_pair(node.id, o);
        if (auto it = values_.find(key); it != values_.end()) return it->second;
        const NodeDef& def = *findNodeDef(node.type);
        Instruction ins;
        ins.op = interpreterOp(def.type);
        for (std::size_t i : inputOrder(node)) ins.inputs[i] = input(node, def.inputs[i]);
        ins.params = static_cast<int>(program_.params.size() / 4);
        for (const ParamDef& p : def.params)
            if (p.type != ParamType::String && !p.inputValue) param(graph_.param(node, p.name).number);
        if (isNoise(ins.op)) packPerlinParams(ins.params);
        if (def.outputs.size() > 1) ins.aux = o;  // which output: split's component, a pattern's fac or colour, voronoi's distance or colour
        if (def.readsImage) ins.aux = imageSlot(node);
        ins.floatCore = isFloatCoreOp(def.type) && validated_.pinType(node, def.outputs[static_cast<std::size_t>(o)]) == PinType::Float;
        program_.families |= interpreterFamilies(graph_, node);
        return values_[key] = emit(ins);
    }

    int constant(const std::array<double, 3>& v) {
        Instruction ins;
        ins.op = interpreterOp("constant_vec3");
        ins.params = static_cast<int>(program_.params.size() / 4);
        param(v);
        return emit(ins);
    }

    // Lowers one entry whose root is `root` of the given dimension: its schedule and registers, kept
    // until write() appends every entry to the program. Constants are preloaded — one texel each,
    // copied into their registers before the phases run, without a pass of the instruction switch —
    // unless holding them from the start would take more registers than there are; then they stay
    // instructions.
    void finishEntry(InterpreterEntry entry, int root, int dimension) {
        std::optional<Allocation> allocation = allocate(root, true);
        if (!allocation) allocation = allocate(root, false);
        if (!allocation) {
            overflow_ = true;
            return;
        }
        const Allocation& a = *allocation;
        for (const Phase& ph : a.phases)
            for (std::size_t i : ph.alu) vectorValues_ = vectorValues_ || !entry_[i].floatCore;
        for (std::size_t i : a.preloads)
            if (entry_[i].op != interpreterOp("constant")) (entry == InterpreterEntry::BaseColor ? baseColorVectorPreload_ : vectorPreload_) = true;
        const int count = static_cast<int>(entry_.size());
        program_.registers = std::max(program_.registers, a.used);
        program_.instructions += count;
        program_.phases += static_cast<int>(a.phases.size());
        if (entry == InterpreterEntry::BaseColor) baseColorIsOnePreload_ = a.phases.empty() && a.preloads.size() == 1;
        tooLong_ = tooLong_ || count > kInterpreterInstructions;
        finished_.push_back({entry, root, dimension, std::move(*allocation), std::move(entry_)});
        entry_.clear();
        values_.clear();
        producers_.clear();
    }

    // Appends every finished entry to the program: its preloads, its phases, then its instructions in
    // phase order. With float loops (floatOperands) an operand may also be the previous instruction's
    // result or an immediate, and a result nobody reads from its register is not stored (encode).
    void write(bool floatOperands) {
        for (FinishedEntry& e : finished_) {
            if (floatOperands) encode(e);
            const Allocation& a = e.allocation;
            const std::map<int, int>& reg = a.reg;
            // A value's register; an unused input reads register 0, or in the float loops stays the code encode() gave it.
            auto registerOf = [&](int value) { return value >= 0 ? reg.at(value) : floatOperands ? value : 0; };
            // The preloads: (register, parameter texel, trace slot, dimension).
            const int firstPreload = static_cast<int>(program_.code.size() / 4);
            for (std::size_t i : a.preloads) {
                const Instruction& ins = e.instructions[i];
                program_.code.insert(program_.code.end(),
                                     {reg.at(ins.output), ins.params, ins.trace, ins.op == interpreterOp("constant") ? 1 : 3});
            }
            // The phase table: (first noise instruction texel, count, first other instruction texel, count).
            const int firstPhase = static_cast<int>(program_.code.size() / 4);
            int next = firstPhase + static_cast<int>(a.phases.size());
            for (const Phase& ph : a.phases) {
                const int noise = static_cast<int>(ph.noise.size()), alu = static_cast<int>(ph.alu.size());
                program_.code.insert(program_.code.end(), {next, noise, next + 2 * noise, alu});
                next += 2 * (noise + alu);
            }
            for (const Phase& ph : a.phases)
                for (const std::vector<std::size_t>* batch : {&ph.noise, &ph.alu})
                    for (std::size_t i : *batch) {
                        const Instruction& ins = e.instructions[i];
                        program_.code.insert(program_.code.end(), {ins.op, registerOf(ins.output), ins.params, ins.aux, registerOf(ins.inputs[0]),
                                                                   registerOf(ins.inputs[1]), registerOf(ins.inputs[2]), ins.trace});
                    }
            const std::size_t header = static_cast<std::size_t>(4 * static_cast<int>(e.entry));
            program_.code[header] = firstPhase;
            program_.code[header + 1] = static_cast<int>(a.phases.size());
            program_.code[header + 2] = reg.at(e.root);
            program_.code[header + 3] = e.dimension;
            const std::size_t preloadHeader = static_cast<std::size_t>(4 * (kInterpreterEntries + static_cast<int>(e.entry)));
            program_.code[preloadHeader] = firstPreload;
            program_.code[preloadHeader + 1] = static_cast<int>(a.preloads.size());
        }
        finished_.clear();
    }

    // Marks the instruction that made `value` (if one did) to write it to a trace slot.
    void trace(int value, int slot) {
        if (auto it = producers_.find(value); it != producers_.end()) entry_[it->second].trace = slot;
    }

    bool overflow() const { return overflow_; }
    bool tooLong() const { return tooLong_; }
    // The base colour entry is a single preloaded constant (GraphProgram::constantBaseColor).
    bool baseColorIsOnePreload() const { return baseColorIsOnePreload_; }
    // The float loops can run the program (GraphProgram::floatValues) but for its families.
    bool floatLoopsFit(const GraphProgram& program) const {
        return !vectorValues_ && !vectorPreload_ && (!baseColorVectorPreload_ || program.constantBaseColor) &&
               program.registers <= kInterpreterSurfaceRegisters + kInterpreterFloatRegisters;
    }

private:
    // A phase runs its noise instructions, then the others (interpreter.glsl). Drivers that run every
    // branch of a SIMD group (llvmpipe masks branches; only a loop's back edge really jumps) then pay
    // for Perlin noise once per noise octave, not once per instruction; an empty batch costs one
    // masked pass of its loop, so the schedule avoids them.
    struct Phase {
        std::vector<std::size_t> noise, alu;  // indices into entry_, each batch in list order
    };
    static bool isNoise(int op) {
        return op == interpreterOp("noise") || op == interpreterOp("fbm") || op == interpreterOp("turbulence") ||
               op == interpreterOp("ridged_multifractal");
    }
    // List order (the register-frugal post-order) is kept: a phase is a run of noise instructions and
    // the run of others after it. Only to fill an empty noise batch does a noise instruction move up,
    // before the others of the current phase (none of which it reads), so a graph that starts with
    // other nodes wastes no pass; the next noise instruction after the others opens a new phase.
    std::vector<Phase> schedule(bool preload) const {
        std::vector<Phase> phases(1);
        std::set<int> others;  // outputs of the current phase's non-noise batch
        for (std::size_t i = 0; i < entry_.size(); ++i) {
            const Instruction& ins = entry_[i];
            if (preload && isConstant(ins.op)) continue;
            Phase& current = phases.back();
            if (!isNoise(ins.op)) {
                current.alu.push_back(i);
                others.insert(ins.output);
                continue;
            }
            bool readsOthers = false;
            for (int in : ins.inputs) readsOthers = readsOthers || others.count(in);
            if (current.alu.empty() || (current.noise.empty() && !readsOthers)) {
                current.noise.push_back(i);
                continue;
            }
            phases.emplace_back().noise.push_back(i);
            others.clear();
        }
        if (phases.front().noise.empty() && phases.front().alu.empty()) phases.clear();  // only constants: no pass at all
        return phases;
    }

    // The Perlin family's parameter texels, one per parameter in definition order (frequency,
    // amplitude, then noise's offset or the fractals' octaves, lacunarity, gain and ridge offset),
    // packed into two: (frequency, amplitude, lacunarity, gain) and (offset or octaves, ridge offset
    // in w), so each instruction fetches two texels instead of six (relevo_interpPerlin).
    void packPerlinParams(int first) {
        const std::size_t at = 4 * static_cast<std::size_t>(first);
        std::array<float, 24> t{};
        std::copy_n(program_.params.begin() + static_cast<std::ptrdiff_t>(at), std::min<std::size_t>(t.size(), program_.params.size() - at), t.begin());
        program_.params.resize(at);
        const auto lane = [&](int texel, int k) { return t[static_cast<std::size_t>(4 * texel + k)]; };
        program_.params.insert(program_.params.end(), {lane(0, 0), lane(1, 0), lane(3, 0), lane(4, 0), lane(2, 0), lane(2, 1), lane(2, 2), lane(5, 0)});
    }

    static bool isConstant(int op) {
        return op == interpreterOp("constant") || op == interpreterOp("constant_vec3") || op == interpreterOp("color");
    }

    // An entry's schedule and registers: its preloaded constants (none unless preload), its phases,
    // and the register of every value; empty when the values live at once need more registers than
    // there are.
    struct Allocation {
        std::vector<std::size_t> preloads;
        std::vector<Phase> phases;
        std::map<int, int> reg;  // value → register
        int used = kInterpreterSurfaceRegisters;
    };
    std::optional<Allocation> allocate(int root, bool preload) const {
        Allocation a;
        a.phases = schedule(preload);
        std::vector<std::size_t> order;
        if (preload)
            for (std::size_t i = 0; i < entry_.size(); ++i)
                if (isConstant(entry_[i].op)) order.push_back(i);
        a.preloads = order;
        for (const Phase& ph : a.phases) {
            order.insert(order.end(), ph.noise.begin(), ph.noise.end());
            order.insert(order.end(), ph.alu.begin(), ph.alu.end());
        }
        // Last readers, then registers: a value's register is free once its last reader has read it
        // (an instruction reads every input before it writes its output, so it may reuse one).
        std::map<int, std::size_t> lastUse;
        for (std::size_t at = 0; at < order.size(); ++at)
            for (int in : entry_[order[at]].inputs)
                if (in >= kFirstValue) lastUse[in] = at;
        lastUse[root] = order.size();
        for (int s = 0; s < kInterpreterSurfaceRegisters; ++s) a.reg[s] = s;
        std::set<int> free;
        for (int r = kInterpreterSurfaceRegisters; r < kInterpreterRegisters; ++r) free.insert(r);
        for (std::size_t at = 0; at < order.size(); ++at) {
            const Instruction& ins = entry_[order[at]];
            for (int v : ins.inputs)
                if (v >= kFirstValue && lastUse.at(v) == at) free.insert(a.reg.at(v));
            if (free.empty()) return std::nullopt;
            const int out = *free.begin();
            free.erase(free.begin());
            a.reg[ins.output] = out;
            a.used = std::max(a.used, out + 1);
            if (!lastUse.count(ins.output)) free.insert(out);  // nobody reads it (e.g. an unused split part)
        }
        return a;
    }

    struct FinishedEntry {
        InterpreterEntry entry;
        int root, dimension;
        Allocation allocation;
        std::vector<Instruction> instructions;
    };

    // The float loops' operands and stores (kInterpAccumulator, kInterpImmediate, kInterpNoStore): an
    // input that is the previous instruction's result in the same batch, or that the op does not
    // read, comes from the accumulator; a preloaded float constant read by an op without parameters
    // comes as an immediate, in a parameter texel of the instruction's own; the rest from registers.
    // Only the results and constants some instruction reads from a register (or the entry returns,
    // or a trace records at its preload) are then stored or preloaded: llvmpipe pays for each
    // register access in every lane.
    void encode(FinishedEntry& e) {
        std::vector<Instruction>& list = e.instructions;
        std::map<int, const Instruction*> constants;  // value → its preloaded float constant
        for (std::size_t i : e.allocation.preloads)
            if (list[i].op == interpreterOp("constant")) constants[list[i].output] = &list[i];
        std::set<int> fromRegister{e.root};
        for (const Phase& ph : e.allocation.phases) {
            for (std::size_t i : ph.noise)
                for (int in : list[i].inputs)
                    if (in >= 0) fromRegister.insert(in);
            int previous = -1;  // the value in the accumulator
            for (std::size_t i : ph.alu) {
                Instruction& ins = list[i];
                std::array<double, 3> immediate{0.0, 0.0, 0.0};
                bool immediates = false;
                for (std::size_t k = 0; k < ins.inputs.size(); ++k) {
                    int& in = ins.inputs[k];
                    const auto constant = constants.find(in);
                    if (in < 0 || (in == previous && ins.op != interpreterOp("split"))) {
                        in = kInterpAccumulator;
                    } else if (takesImmediates(ins.op) && k < 2 && constant != constants.end()) {
                        immediate[k] = program_.params[4 * static_cast<std::size_t>(constant->second->params)];
                        in = kInterpImmediate;
                        immediates = true;
                    } else {
                        fromRegister.insert(in);
                    }
                }
                if (immediates) {
                    ins.params = static_cast<int>(program_.params.size() / 4);
                    param(immediate);
                }
                previous = ins.output;
            }
        }
        for (const Phase& ph : e.allocation.phases)
            for (std::size_t i : ph.alu)
                if (!fromRegister.count(list[i].output)) list[i].output = kInterpNoStore;
        std::vector<std::size_t>& preloads = e.allocation.preloads;
        preloads.erase(std::remove_if(preloads.begin(), preloads.end(),
                                      [&](std::size_t i) { return !fromRegister.count(list[i].output) && list[i].trace < 0; }),
                       preloads.end());
    }
    // The float ops of the core without parameters: their parameter texel may hold immediates.
    static bool takesImmediates(int op) {
        return op == interpreterOp("add") || op == interpreterOp("subtract") || op == interpreterOp("multiply") ||
               op == interpreterOp("max") || op == interpreterOp("min");
    }

    // Sethi–Ullman: the input whose subgraph needs the most registers first, so a value waits in a
    // register only while smaller subgraphs run (a right-leaning chain of adds needs two, not its depth).
    std::vector<std::size_t> inputOrder(const Node& node) {
        const NodeDef& def = *findNodeDef(node.type);
        std::vector<std::size_t> order;
        for (std::size_t i = 0; i < def.inputs.size() && i < 3; ++i) order.push_back(i);
        std::vector<int> needs;
        for (std::size_t i : order) needs.push_back(inputNeed(node, def.inputs[i]));
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return needs[a] > needs[b]; });
        return order;
    }
    int inputNeed(const Node& node, const PinDef& pin) {
        auto src = validated_.sourceOf.find({node.id, pin.name});
        return src == validated_.sourceOf.end() ? 1 : need(*graph_.findNode(src->second.node));
    }
    // The registers a node's subgraph needs, counted as a tree (shared nodes may need fewer).
    int need(const Node& node) {
        if (auto it = needs_.find(node.id); it != needs_.end()) return it->second;
        const NodeDef& def = *findNodeDef(node.type);
        std::vector<int> inputs;
        for (const PinDef& pin : def.inputs) inputs.push_back(inputNeed(node, pin));
        std::sort(inputs.rbegin(), inputs.rend());
        int n = 1;
        for (std::size_t i = 0; i < inputs.size(); ++i) n = std::max(n, inputs[i] + static_cast<int>(i));
        return needs_[node.id] = n;
    }

    int emit(Instruction ins) {
        ins.output = kFirstValue + next_++;
        producers_[ins.output] = entry_.size();
        entry_.push_back(ins);
        return ins.output;
    }

    // conversionTable() allows float → vecN splats besides identity; a narrower type reads lane 0 on.
    int convert(int value, PinType from, PinType to) {
        if (from != PinType::Float || to == PinType::Float) return value;
        Instruction ins;
        ins.op = interpreterOp(kSplatOp);
        ins.inputs[0] = value;
        return emit(ins);
    }

    void param(const std::array<double, 3>& v) {
        for (double x : v) program_.params.push_back(static_cast<float>(x));
        program_.params.push_back(0.0f);
    }

    int imageSlot(const Node& node) {
        for (const SamplerBinding& s : program_.images)
            if (s.node == node.id) return s.unit;
        const int slot = static_cast<int>(program_.images.size());
        program_.images.push_back({"u_interpImages[" + std::to_string(slot) + "]", node.id, graph_.param(node, "path").text, slot});
        return slot;
    }

    const Graph& graph_;
    const ValidatedGraph& validated_;
    GraphProgram& program_;
    std::vector<Instruction> entry_;
    std::map<std::pair<NodeId, int>, int> values_;
    std::map<NodeId, int> needs_;
    std::map<int, std::size_t> producers_;  // value → its instruction in entry_
    std::vector<FinishedEntry> finished_;   // lowered entries, until write()
    int next_ = 0;
    bool overflow_ = false, tooLong_ = false, baseColorIsOnePreload_ = false;
    bool vectorValues_ = false;             // some entry's switch runs an instruction that is not a float op of the core
    bool vectorPreload_ = false, baseColorVectorPreload_ = false;  // a vec3 constant (outside, inside the base colour)
};

}  // namespace

std::span<const std::string_view> interpreterOps() { return kOps; }

unsigned interpreterFamilies(const Graph& graph, const Node& node) {
    // A fractal's basis is a parameter, known here: its case holds each basis under its own family.
    if (node.type == "fractal") return graph.param(node, "basis").asInt() == 2 ? kInterpCellular : kInterpGradientNoise;
    static constexpr std::pair<std::string_view, unsigned> kFamilies[] = {
        {"voronoi", kInterpCellular},         {"voronoi_2d", kInterpCellular},       {"value_noise", kInterpGradientNoise},
        {"value_noise_2d", kInterpGradientNoise}, {"simplex", kInterpGradientNoise}, {"simplex_2d", kInterpGradientNoise},
        {"domain_warp", kInterpGradientNoise}, {"checker", kInterpPatterns},         {"bricks", kInterpPatterns},
        {"hex_tiles", kInterpPatterns},       {"wave", kInterpPatterns},             {"gradient_texture", kInterpPatterns},
        {"mix_color", kInterpPatterns},       {"hsv", kInterpPatterns},              {"color_ramp", kInterpRamps},
        {"float_curve", kInterpRamps},        {"pow", kInterpShaping},               {"remap", kInterpShaping},
        {"sin", kInterpShaping},              {"smoothstep", kInterpShaping},        {"step", kInterpShaping},
        {"fract", kInterpShaping},            {"floor", kInterpShaping},             {"modulo", kInterpShaping},
        {"terrace", kInterpShaping},          {"map_range", kInterpShaping},         {"transform", kInterpVectors},
        {"dot_product", kInterpVectors},      {"cross_product", kInterpVectors},     {"length", kInterpVectors},
        {"distance", kInterpVectors},         {"normalize", kInterpVectors},         {"vector_scale", kInterpVectors},
        {"vector_rotate", kInterpVectors},    {"image_height", kInterpImages},       {"abs", kInterpArithmetic},
        {"divide", kInterpArithmetic},        {"clamp", kInterpArithmetic},          {"mix", kInterpArithmetic},
        {"combine", kInterpArithmetic},      {"parameter", kInterpArithmetic},
    };
    for (const auto& [type, family] : kFamilies)
        if (type == node.type) return family;
    return 0;  // the Perlin family and the core arithmetic
}

bool isFloatCoreOp(std::string_view type) {
    static constexpr std::string_view kFloatCore[] = {"add", "subtract", "multiply", "max", "min", "constant", "split", "stripes"};
    return std::find(std::begin(kFloatCore), std::end(kFloatCore), type) != std::end(kFloatCore);
}

int interpreterOp(std::string_view name) {
    const auto it = std::find(kOps.begin(), kOps.end(), name);
    return it == kOps.end() ? -1 : static_cast<int>(it - kOps.begin());
}

namespace {

// The displacement and base colour entries every lowered program has.
void lowerOutputs(Lowering& lowering, const Node& out, const ValidatedGraph& validated, GraphProgram& program) {
    const NodeDef& def = *findNodeDef(out.type);
    auto pin = [&](std::string_view name) { return def.inputs[static_cast<std::size_t>(def.inputIndex(name))]; };
    lowering.finishEntry(InterpreterEntry::Displacement, lowering.input(out, pin("displacement")), 1);
    lowering.finishEntry(InterpreterEntry::BaseColor, lowering.input(out, pin("base_color")), 3);
    program.constantBaseColor = !validated.sourceOf.count({out.id, "base_color"}) && lowering.baseColorIsOnePreload();
}

// Writes the lowered entries into the program (the lowering holds it by reference) and checks its limits.
Result<GraphProgram> finished(GraphProgram& program, Lowering& lowering) {
    program.floatValues = program.families == 0 && lowering.floatLoopsFit(program);
    lowering.write(program.floatValues);
    const auto over = [](std::string why) { return Diagnostic::error(ErrorCode::Limit, std::move(why)); };
    if (program.images.size() > static_cast<std::size_t>(kInterpreterImages))
        return over(std::to_string(program.images.size()) + " image nodes; the interpreter samples at most " + std::to_string(kInterpreterImages));
    if (lowering.overflow()) return over("more values live at once than the interpreter's " + std::to_string(kInterpreterRegisters) + " registers");
    if (lowering.tooLong()) return over("more than " + std::to_string(kInterpreterInstructions) + " instructions in one function");
    return std::move(program);
}

}  // namespace

Result<GraphProgram> lowerGraph(const Graph& graph, const ValidatedGraph& validated, const GenerateOptions& options) {
    GraphProgram program;
    program.code.assign(4 * kInterpreterHeaderTexels, 0);
    Lowering lowering(graph, validated, program);
    const Node& out = *graph.findNode(validated.outputNode);
    lowerOutputs(lowering, out, validated, program);

    // The probe, as relevo_probe in core/glsl_generator.cpp: a node's output, an input of the output
    // node, the displacement when there is none, zero when it names nothing.
    const NodeDef& outDef = *findNodeDef(out.type);
    int probe = -1, probeDimension = 1;
    if (!options.probe) {
        probe = lowering.input(out, outDef.inputs[static_cast<std::size_t>(outDef.inputIndex("displacement"))]);
    } else if (const Node* probed = graph.findNode(options.probe->node)) {
        const NodeDef& def = *findNodeDef(probed->type);
        if (const int o = def.outputIndex(options.probe->pin); o >= 0) {
            probe = lowering.output(*probed, o);
            probeDimension = dimension(validated.pinType(*probed, def.outputs[static_cast<std::size_t>(o)]));
        } else if (probed->id == out.id && def.inputIndex(options.probe->pin) >= 0) {
            const PinDef& pin = def.inputs[static_cast<std::size_t>(def.inputIndex(options.probe->pin))];
            probe = lowering.input(out, pin);
            probeDimension = dimension(pin.type);
        }
    }
    if (probe < 0) {
        probe = lowering.constant({0.0, 0.0, 0.0});
        probeDimension = 3;
    }
    lowering.finishEntry(InterpreterEntry::Probe, probe, probeDimension);
    return finished(program, lowering);
}

Result<GraphProgram> lowerGraphForTrace(const Graph& graph, const ValidatedGraph& validated) {
    GraphProgram program;
    program.code.assign(4 * kInterpreterHeaderTexels, 0);
    Lowering lowering(graph, validated, program);
    lowerOutputs(lowering, *graph.findNode(validated.outputNode), validated, program);
    int last = -1;
    for (NodeId id : validated.order) {
        const Node& node = *graph.findNode(id);
        const NodeDef& def = *findNodeDef(node.type);
        // The output; position, uv, normal; a reroute, whose value is its input's (tracing it would
        // take the upstream node's trace slot).
        if (def.outputs.empty() || def.readsSurfacePoint || node.type == "reroute") continue;
        last = lowering.output(node, 0);
        lowering.trace(last, static_cast<int>(program.traced.size()));
        program.traced.push_back(id);
    }
    lowering.finishEntry(InterpreterEntry::Probe, last < 0 ? lowering.constant({0.0, 0.0, 0.0}) : last, 3);
    return finished(program, lowering);
}

MaterialGlsl interpreterMaterial(const GraphProgram& program, bool traced) {
    MaterialGlsl m;
    // The families' #defines first (fixed names, never preset text): a graph without them compiles
    // the interpreter exactly as before, without their cases.
    if (program.families & kInterpGradientNoise) m.code += glsl::defineLine(kInterpGradientNoiseDefine);
    if (program.families & kInterpCellular) m.code += glsl::defineLine(kInterpCellularDefine);
    if (program.families & kInterpPatterns) m.code += glsl::defineLine(kInterpPatternsDefine);
    if (program.families & kInterpRamps) m.code += glsl::defineLine(kInterpRampsDefine);
    if (program.families & kInterpShaping) m.code += glsl::defineLine(kInterpShapingDefine);
    if (program.families & kInterpVectors) m.code += glsl::defineLine(kInterpVectorsDefine);
    if (program.families & kInterpImages) m.code += glsl::defineLine(kInterpImagesDefine);
    if (program.families & kInterpArithmetic) m.code += glsl::defineLine(kInterpArithmeticDefine);
    if (program.constantBaseColor) m.code += glsl::defineLine(kInterpConstantBaseColorDefine);
    if (program.floatValues) m.code += glsl::defineLine(kInterpFloatValuesDefine);
    m.code += glsl::includeLine(traced ? "interpreter/trace_material.glsl" : "interpreter/material.glsl") + "\n";
    m.samplers = program.images;
    return m;
}

}  // namespace relevo
