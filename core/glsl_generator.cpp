// GLSL generation in passes: prune → order → schedule → name → emit (template assembly and log mapping:
// core/glsl_assembly.cpp).
#include "core/glsl_generator.h"

#include <algorithm>
#include <charconv>
#include <set>
#include <span>
#include <string_view>

#include "core/glsl_syntax.h"

namespace relevo {
namespace {

// [SECTION] Lookups, made once per generation: Graph::findNode is a linear search and every node is
// visited several times per function, which made generation quadratic in the graph's size.
struct NodeEntry;
// An output linked into an input pin.
struct Source {
    const NodeEntry* node = nullptr;  // null: the input is not linked
    int output = 0;                   // index into node->def->outputs
};
struct NodeEntry {
    NodeId id = 0;
    const Node* node = nullptr;
    const NodeDef* def = nullptr;
    PinType genericType = PinType::Float;  // what validation resolved its generic pins to
    std::span<Source> inputs;              // per input pin of def (in NodeIndex's storage)
    std::size_t slot = 0;                  // its index in the NodeIndex, for per-node flags

    // The concrete type of one of its pins, as ValidatedGraph::pinType gives it.
    PinType pinType(const PinDef& pin) const { return pin.type == PinType::Generic ? genericType : pin.type; }
};

class NodeIndex {
public:
    NodeIndex(const Graph& g, const ValidatedGraph& v) {
        entries_.reserve(g.nodes.size());
        for (const Node& n : g.nodes) entries_.push_back({n.id, &n, findNodeDef(n.type), PinType::Float, {}, 0});
        std::stable_sort(entries_.begin(), entries_.end(), [](const NodeEntry& a, const NodeEntry& b) { return a.id < b.id; });
        // The first node of an id in file order, like Graph::findNode (a valid graph has one per id).
        entries_.erase(std::unique(entries_.begin(), entries_.end(), [](const NodeEntry& a, const NodeEntry& b) { return a.id == b.id; }),
                       entries_.end());
        std::size_t inputs = 0;
        for (const NodeEntry& e : entries_) inputs += e.def ? e.def->inputs.size() : 0;
        sources_.resize(inputs);
        // genericTypes is sorted by id too: walk it beside the entries.
        auto generic = v.genericTypes.begin();
        for (std::size_t i = 0, used = 0; i < entries_.size(); ++i) {
            NodeEntry& e = entries_[i];
            e.slot = i;
            if (e.def) {
                e.inputs = std::span<Source>(sources_).subspan(used, e.def->inputs.size());
                used += e.inputs.size();
            }
            while (generic != v.genericTypes.end() && generic->first < e.id) ++generic;
            if (generic != v.genericTypes.end() && generic->first == e.id) e.genericType = generic->second;
        }
        // Pin names are unique within a definition, so each link fills exactly one input.
        NodeEntry* target = nullptr;
        for (const auto& [to, from] : v.sourceOf) {
            if (!target || target->id != to.node) target = mutableFind(to.node);  // sourceOf is sorted by target
            const NodeEntry* source = find(from.node);
            if (!target || !target->def || !source || !source->def) continue;
            const int input = target->def->inputIndex(to.pin);
            if (input >= 0) target->inputs[static_cast<std::size_t>(input)] = {source, source->def->outputIndex(from.pin)};
        }
    }
    // Null for an id the graph lacks (a probe may name one).
    const NodeEntry* find(NodeId id) const {
        auto it = std::lower_bound(entries_.begin(), entries_.end(), id, [](const NodeEntry& e, NodeId i) { return e.id < i; });
        return it != entries_.end() && it->id == id ? &*it : nullptr;
    }
    const NodeEntry& at(NodeId id) const { return *find(id); }
    std::size_t size() const { return entries_.size(); }

private:
    NodeEntry* mutableFind(NodeId id) { return const_cast<NodeEntry*>(find(id)); }
    std::vector<NodeEntry> entries_;  // by id
    std::vector<Source> sources_;     // every entry's inputs
};

// The nodes of a function, as entries.
using Nodes = std::vector<const NodeEntry*>;
// A set of nodes, as a flag per NodeEntry::slot.
using NodeSet = std::vector<bool>;

// [SECTION] Pass 1: prune — the nodes a set of input pins depends on.
NodeSet upstreamOf(const std::vector<PinRef>& roots, const ValidatedGraph& v, const NodeIndex& index) {
    NodeSet seen(index.size(), false);
    Nodes stack;
    for (const PinRef& r : roots)
        if (auto it = v.sourceOf.find(r); it != v.sourceOf.end())
            if (const NodeEntry* source = index.find(it->second.node)) stack.push_back(source);
    while (!stack.empty()) {
        const NodeEntry* n = stack.back();
        stack.pop_back();
        if (seen[n->slot]) continue;
        seen[n->slot] = true;
        for (const Source& s : n->inputs)
            if (s.node) stack.push_back(s.node);
    }
    return seen;
}

// [SECTION] Pass 2: order — the validated topological order restricted to a set.
Nodes inOrder(const NodeSet& nodes, const Nodes& order) {
    Nodes out;
    for (const NodeEntry* n : order)
        if (nodes[n->slot]) out.push_back(n);
    return out;
}

// [SECTION] Pass 3: schedule — the order a function's nodes go out in, and which go together.
// Nodes go out in topological order, except that the Perlin family and the fractal nodes
// (NodeDef::octaveLoop) wait until no other node can go. Then, when kPerlinBatchMin or more nodes of
// the Perlin family are ready, they go out as one Perlin batch (Emitter::perlinBatch); else a ready
// Perlin noise goes out alone; and only when nothing else can go does every ready fractal node run
// its octaves in one shared loop (an octave group). The loops in a function are then as many as the
// graph's noise nodes are deep, not as many as they are: a long sequence of loops is what makes
// Mesa's LLVM back end (loop strength reduction over scalar evolution) take exponential time.
constexpr std::size_t kPerlinBatchMin = 3;

// The GLSL rule constant (lib/fractal.glsl) of a node of the Perlin family; null for other types.
const char* perlinRule(const NodeDef& def) {
    if (def.type == "noise") return "RELEVO_PERLIN_NOISE";
    if (def.type == "fbm") return "RELEVO_PERLIN_FBM";
    if (def.type == "turbulence") return "RELEVO_PERLIN_TURBULENCE";
    if (def.type == "ridged_multifractal") return "RELEVO_PERLIN_RIDGED";
    return nullptr;
}

struct Step {
    enum Kind { Call, PerlinBatch, OctaveGroup } kind;
    Nodes nodes;  // one for a call
};
using Schedule = std::vector<Step>;

Schedule schedule(const Nodes& nodes, std::size_t indexSize) {
    Schedule steps;
    NodeSet done(indexSize, false);
    Nodes pending = nodes;
    auto ready = [&](const NodeEntry* n) {
        for (const Source& s : n->inputs)
            if (s.node && !done[s.node->slot]) return false;
        return true;
    };
    // Takes the ready nodes `pick` accepts out of pending, in order.
    auto take = [&](auto pick) {
        Nodes taken, rest;
        for (const NodeEntry* n : pending) (ready(n) && pick(n) ? taken : rest).push_back(n);
        pending = std::move(rest);
        for (const NodeEntry* n : taken) done[n->slot] = true;
        return taken;
    };
    auto calls = [&](const Nodes& taken) {
        for (const NodeEntry* n : taken) steps.push_back({Step::Call, {n}});
        return !taken.empty();
    };
    while (!pending.empty()) {
        if (calls(take([](const NodeEntry* n) { return !n->def->octaveLoop && !perlinRule(*n->def); }))) continue;
        std::size_t perlin = 0;
        for (const NodeEntry* n : pending) perlin += ready(n) && perlinRule(*n->def);
        if (perlin >= kPerlinBatchMin) {
            steps.push_back({Step::PerlinBatch, take([](const NodeEntry* n) { return perlinRule(*n->def) != nullptr; })});
            continue;
        }
        if (calls(take([](const NodeEntry* n) { return !n->def->octaveLoop; }))) continue;
        steps.push_back({Step::OctaveGroup, take([](const NodeEntry*) { return true; })});
    }
    return steps;
}

// [SECTION] Pass 4: name — every identifier from node ids and definition indices only. Names are
// appended in place (the emitter writes thousands of them); the string forms are for the bindings.
// What a function computes: values, or jets (values with their derivatives, shaders/lib/jet.glsl).
enum class Flavour { Value, Jet };
void appendNumber(std::string& out, long long n) {
    char digits[24];
    out.append(digits, std::to_chars(std::begin(digits), std::end(digits), n).ptr);
}
void appendOutputName(std::string& out, NodeId id, int output, Flavour f = Flavour::Value) {
    out += f == Flavour::Jet ? 'j' : 'n';
    appendNumber(out, id);
    out += '_';
    appendNumber(out, output);
}
void appendUniformName(std::string& out, NodeId id, int param) {
    out += "u_n";
    appendNumber(out, id);
    out += "_p";
    appendNumber(out, param);
}
void appendSamplerName(std::string& out, NodeId id) {
    out += "u_n";
    appendNumber(out, id);
    out += "_image";
}
std::string outputName(NodeId id, int output, Flavour f = Flavour::Value) {
    std::string name;
    appendOutputName(name, id, output, f);
    return name;
}
std::string uniformName(NodeId id, int param) {
    std::string name;
    appendUniformName(name, id, param);
    return name;
}
std::string samplerName(NodeId id) {
    std::string name;
    appendSamplerName(name, id);
    return name;
}

// Writes the ", " between a call's arguments.
class Arguments {
public:
    explicit Arguments(std::string& out) : out_(out) {}
    // Where the next argument goes.
    std::string& next() {
        if (!first_) out_ += ", ";
        first_ = false;
        return out_;
    }

private:
    std::string& out_;
    bool first_ = true;
};

// [SECTION] Pass 5: emit. Lines are written straight into the output, piece by piece.
class Emitter {
public:
    Emitter(const NodeIndex& index, const ValidatedGraph& v) : index_(index), validated_(v) {}

    void line(std::string_view text) {
        out_ += text;
        out_ += '\n';
        ++glueLine_;
    }
    // Returns to the glue code's own numbering after node-attributed lines.
    void resumeGlue() { glsl::appendLineMarker(out_, glueLine_ + 1, kMaterialSource); }
    // A node-attributed line: its #line marker, then the text the caller appends, then endNodeLine().
    std::string& beginNodeLine(NodeId id) {
        glsl::appendLineMarker(out_, 1, kNodeSourceBase + id);
        return out_;
    }
    void endNodeLine() {
        out_ += '\n';
        ++glueLine_;
        resumeGlue();
    }
    void nodeLine(NodeId id, std::string_view text) {
        beginNodeLine(id) += text;
        endNodeLine();
    }

    // Declarations and the call of one node, inside a function whose arguments are
    // posObject, uv and normalObject.
    void emitCall(const NodeEntry& n, Flavour flavour) {
        const NodeId id = n.id;
        std::string& out = beginNodeLine(id);
        out += "    ";
        for (std::size_t o = 0; o < n.def->outputs.size(); ++o) appendDeclaration(out, n, o, flavour);
        appendNodeFunction(out, *n.def, "", flavour);
        out += '(';
        Arguments args(out);
        appendInputsAndParams(args, n, flavour, true);
        for (std::size_t o = 0; o < n.def->outputs.size(); ++o) appendOutputName(args.next(), id, static_cast<int>(o), flavour);
        out += ");";
        endNodeLine();
    }

    // The arguments a node's functions take before its outputs: the surface point (where it reads
    // it), the inputs (withInputs), the parameters' uniforms and the image's sampler. GLSL binds them
    // by position, so this order is the snippets' contract: tests/core/glsl_signature_test.cpp checks
    // every shaders/nodes/<type>.glsl against it, argument by argument, by type and by name.
    void appendInputsAndParams(Arguments& args, const NodeEntry& n, Flavour flavour, bool withInputs) const {
        const NodeDef& def = *n.def;
        if (def.readsSurfacePoint) {
            args.next() += "posObject";
            args.next() += "uv";
            args.next() += "normalObject";
        }
        if (withInputs)
            for (std::size_t i = 0; i < def.inputs.size(); ++i) appendInputExpression(args.next(), n, i, flavour);
        for (std::size_t p = 0; p < def.params.size(); ++p) {
            if (def.params[p].type == ParamType::String || def.params[p].inputValue) continue;
            if (isSpecialised(def, p)) appendNumber(args.next(), specialisedValue(n, p));
            else appendParamUniform(args.next(), n, p);
        }
        if (def.readsImage) appendSamplerName(args.next(), n.id);
    }
    std::string inputsAndParams(const NodeEntry& n, Flavour flavour, bool withInputs) const {
        std::string text;
        Arguments args(text);
        appendInputsAndParams(args, n, flavour, withInputs);
        return text;
    }

    // NodeDef::specialisedParams: an integer constant in the code instead of a uniform.
    static bool isSpecialised(const NodeDef& def, std::size_t p) {
        return std::find(def.specialisedParams.begin(), def.specialisedParams.end(), static_cast<int>(p)) != def.specialisedParams.end();
    }
    static long long specialisedValue(const NodeEntry& n, std::size_t p) {
        const ParamDef& param = n.def->params[p];
        const auto it = n.node->params.find(param.name);
        return (it != n.node->params.end() ? it->second : param.defaultValue).asInt();
    }

    // "float n5_0; " (or the jet's type and name).
    static void appendDeclaration(std::string& out, const NodeEntry& n, std::size_t output, Flavour flavour) {
        const PinType type = n.pinType(n.def->outputs[output]);
        out += flavour == Flavour::Jet ? glsl::jetTypeName(type) : glsl::typeName(type);
        out += ' ';
        appendOutputName(out, n.id, static_cast<int>(output), flavour);
        out += "; ";
    }
    static std::string declaration(const NodeEntry& n, std::size_t output, Flavour flavour) {
        std::string text;
        appendDeclaration(text, n, output, flavour);
        return text;
    }

    static void appendNodeFunction(std::string& out, const NodeDef& def, std::string_view part, Flavour flavour) {
        out += glsl::nodeFunction(def.type);
        out += part;
        if (flavour == Flavour::Jet) out += "_jet";
    }
    static std::string nodeFunction(const NodeDef& def, std::string_view part, Flavour flavour) {
        std::string text;
        appendNodeFunction(text, def, part, flavour);
        return text;
    }

    // The value of input pin `input` of a node: the output linked into it, converted, or its fallback.
    static void appendInputExpression(std::string& out, const NodeEntry& n, std::size_t input, Flavour flavour) {
        const PinDef& pin = n.def->inputs[input];
        const PinType to = n.pinType(pin);
        auto convert = flavour == Flavour::Jet ? glsl::jetConvert : glsl::convert;
        if (const Source& src = n.inputs[input]; src.node) {
            const PinType fromType = src.node->pinType(src.node->def->outputs[static_cast<std::size_t>(src.output)]);
            if (fromType == to) {
                appendOutputName(out, src.node->id, src.output, flavour);  // what convert gives for equal types
                return;
            }
            out += convert(outputName(src.node->id, src.output, flavour), fromType, to);
            return;
        }
        switch (pin.fallback) {
            case InputDefault::Position: out += convert("posObject", PinType::Vec3, to); return;
            case InputDefault::Normal: out += convert("normalObject", PinType::Vec3, to); return;
            case InputDefault::Uv: out += convert("uv", PinType::Vec2, to); return;
            case InputDefault::Constant:
            case InputDefault::Required: break;
        }
        if (pin.valueParam >= 0) {  // the inline value's uniform, as wide as the pin's type
            const PinType stored = pin.type == PinType::Generic ? PinType::Vec3 : pin.type;
            const std::string value = glsl::leadingComponents(uniformName(n.id, pin.valueParam), stored, to);
            out += flavour == Flavour::Jet ? glsl::jetConstant(value) : value;
            return;
        }
        out += flavour == Flavour::Jet ? glsl::jetLiteral(to, pin.constant) : glsl::literal(to, pin.constant);
    }

    // The value linked into an input of the output node, or its fallback.
    std::string outputInput(const std::string& pinName, Flavour flavour = Flavour::Value) const {
        const NodeEntry& out = index_.at(validated_.outputNode);
        std::string text;
        appendInputExpression(text, out, static_cast<std::size_t>(out.def->inputIndex(pinName)), flavour);
        return text;
    }

    void function(const std::string& signature, const Schedule& steps, const std::string& result,
                  Flavour flavour = Flavour::Value) {
        line(signature + " {");
        for (const Step& step : steps) {
            switch (step.kind) {
                case Step::Call: emitCall(*step.nodes.front(), flavour); break;
                case Step::PerlinBatch: perlinBatch(step.nodes, flavour); break;
                case Step::OctaveGroup: octaveGroup(step.nodes, flavour); break;
            }
        }
        line("    return " + result + ";");
        line("}");
    }

    std::string text() && { return std::move(out_); }

    // [SECTION] Perlin batches. noise, fbm, turbulence and ridged multifractal are one function with
    // the octave rule as an argument (lib/fractal.glsl, relevo_perlinFractal; noise is a one-octave
    // fBm shifted by its offset). When kPerlinBatchMin or more are ready together, one loop calls that
    // function for each of them: the driver sees one noise body for the whole batch instead of one
    // inlined per node, so 64 noise nodes compile about as fast as three. The loop reads the nodes'
    // parameters from uniform arrays (u_perlin_frequency[slot], …; every node that is in a batch in
    // any function has its slot there, perlinSlots) because a dynamically indexed local array is what
    // Mesa compiles worst: it lowers each access to a ladder over the whole array.
    // The uniform array that carries parameter `name` of the Perlin family, and its GLSL type.
    struct PerlinArray {
        const char* param;     // the node parameter
        const char* uniform;   // the array
        const char* glslType;
        bool ridgeOnly;        // "offset" means two things: the ridged multifractal's ridge, noise's shift
    };
    static constexpr PerlinArray kPerlinArrays[] = {
        {"frequency", "u_perlin_frequency", "float", false}, {"amplitude", "u_perlin_amplitude", "float", false},
        {"octaves", "u_perlin_octaves", "int", false},       {"lacunarity", "u_perlin_lacunarity", "float", false},
        {"gain", "u_perlin_gain", "float", false},           {"offset", "u_perlin_ridge", "float", true},
        {"offset", "u_perlin_offset", "vec3", false},
    };
    static const PerlinArray& perlinArray(const NodeDef& def, std::string_view param) {
        const bool ridged = def.type == "ridged_multifractal";
        for (const PerlinArray& a : kPerlinArrays)
            if (param == a.param && (param != "offset" || a.ridgeOnly == ridged)) return a;
        return kPerlinArrays[0];  // unreachable: the family's parameters are all listed
    }
    // Each node's slot in the uniform arrays (-1: its parameters are uniforms of their own).
    void setPerlinSlots(std::vector<int> slots) { perlinSlots_ = std::move(slots); }
    int perlinSlot(const NodeEntry& n) const { return perlinSlots_.empty() ? -1 : perlinSlots_[n.slot]; }

    // Parameter p's uniform: its own (u_n5_p1) or its element of a Perlin array (u_perlin_gain[3]).
    void appendParamUniform(std::string& out, const NodeEntry& n, std::size_t p) const {
        const int slot = perlinSlot(n);
        if (slot < 0) {
            appendUniformName(out, n.id, static_cast<int>(p));
            return;
        }
        out += perlinArray(*n.def, n.def->params[p].name).uniform;
        out += '[';
        appendNumber(out, slot);
        out += ']';
    }
    std::string paramUniform(const NodeEntry& n, std::string_view param) const {
        std::string text;
        appendParamUniform(text, n, static_cast<std::size_t>(n.def->paramIndex(param)));
        return text;
    }

    void perlinBatch(const Nodes& batch, Flavour flavour) {
        const bool jet = flavour == Flavour::Jet;
        const std::string size = std::to_string(batch.size());
        const std::string results = "perlin" + std::to_string(batch.front()->id);
        // The sample points: one for the batch when every node reads the same (the usual case), else
        // one per node in a local array.
        std::vector<std::string> points;
        for (const NodeEntry* n : batch) {
            std::string& p = points.emplace_back();
            appendInputExpression(p, *n, static_cast<std::size_t>(n->def->inputIndex("p")), flavour);
        }
        const bool shared = std::all_of(points.begin(), points.end(), [&](const std::string& p) { return p == points.front(); });
        const std::string pointType = jet ? "mat3" : "vec3";
        line(std::string("    ") + (jet ? "vec3 " : "float ") + results + "[" + size + "];");
        line("    {");
        std::string slots = "        const int slot[" + size + "] = int[" + size + "](", rules = "        const int rule[" + size + "] = int[" + size + "](";
        for (std::size_t k = 0; k < batch.size(); ++k) {
            slots += (k ? ", " : "") + std::to_string(perlinSlot(*batch[k]));
            rules += std::string(k ? ", " : "") + perlinRule(*batch[k]->def);
        }
        line(slots + ");");
        line(rules + ");");
        if (shared) {
            line("        " + pointType + " p = " + points.front() + ";");
        } else {
            line("        " + pointType + " p[" + size + "];");
            for (std::size_t k = 0; k < batch.size(); ++k) nodeLine(batch[k]->id, "        p[" + std::to_string(k) + "] = " + points[k] + ";");
        }
        line("        for (int k = 0; k < " + size + "; ++k) {");
        line("            int s = slot[k];");
        line(std::string("            ") + results + "[k] = " + (jet ? "relevo_perlinFractalJet" : "relevo_perlinFractal") + "(rule[k], " +
             (shared ? "p" : "p[k]") +
             ", u_perlin_frequency[s], u_perlin_amplitude[s], u_perlin_octaves[s], u_perlin_lacunarity[s], u_perlin_gain[s], "
             "u_perlin_ridge[s], u_perlin_offset[s]);");
        line("        }");
        line("    }");
        for (std::size_t k = 0; k < batch.size(); ++k)
            nodeLine(batch[k]->id, "    " + declaration(*batch[k], 0, flavour) + outputName(batch[k]->id, 0, flavour) + " = " + results + "[" +
                                       std::to_string(k) + "];");
    }

    void octaveGroup(const Nodes& group, Flavour flavour) {
        const char* state = flavour == Flavour::Jet ? "RelevoOctaveJets" : "RelevoOctaves";
        auto stateName = [](NodeId id) { return "o" + std::to_string(id); };
        for (const NodeEntry* n : group)
            nodeLine(n->id, "    " + std::string(state) + " " + stateName(n->id) + "; " + nodeFunction(*n->def, "_begin", flavour) +
                                "(" + inputsAndParams(*n, flavour, false) + ", " + stateName(n->id) + ");");
        line("    {");
        line("        int octaves = 0;");
        for (const NodeEntry* n : group) nodeLine(n->id, "        octaves = max(octaves, " + paramUniform(*n, "octaves") + ");");
        line("        for (int i = 0; i < RELEVO_MAX_OCTAVES; ++i) {");
        line("            if (i >= octaves) break;");
        for (const NodeEntry* n : group)
            nodeLine(n->id, "            " + nodeFunction(*n->def, "_octave", flavour) + "(i, " + inputsAndParams(*n, flavour, true) +
                                ", " + stateName(n->id) + ");");
        line("        }");
        line("    }");
        for (const NodeEntry* n : group)
            nodeLine(n->id, "    " + declaration(*n, 0, flavour) + nodeFunction(*n->def, "_end", flavour) + "(" + stateName(n->id) +
                                ", " + outputName(n->id, 0, flavour) + ");");
    }

private:
    const NodeIndex& index_;
    const ValidatedGraph& validated_;
    std::vector<int> perlinSlots_;  // per NodeEntry::slot
    std::string out_;
    int glueLine_ = 0;
};

const char* kArguments = "(vec3 posObject, vec2 uv, vec3 normalObject)";
// Jets of the surface point: its position, uv and normal with their derivatives along two tangents.
const char* kJetArguments = "(mat3 posObject, mat3x2 uv, mat3 normalObject)";

}  // namespace

MaterialGlsl generateMaterial(const Graph& graph, const ValidatedGraph& validated, const GenerateOptions& options) {
    MaterialGlsl result;
    const NodeIndex index(graph, validated);
    Nodes order;  // the validated topological order
    for (NodeId id : validated.order) order.push_back(&index.at(id));
    const NodeId out = validated.outputNode;
    const Nodes displacementNodes = inOrder(upstreamOf({{out, "displacement"}}, validated, index), order);
    const Nodes colorNodes = inOrder(upstreamOf({{out, "base_color"}}, validated, index), order);
    Nodes probeNodes;
    if (options.probe) {
        NodeSet up(index.size(), false);
        if (const NodeEntry* probed = index.find(options.probe->node)) {
            std::vector<PinRef> roots;
            for (const PinDef& pin : probed->def->inputs) roots.push_back({probed->id, pin.name});
            up = upstreamOf(roots, validated, index);
            up[probed->slot] = true;
        }
        probeNodes = inOrder(up, order);
    }
    NodeSet all(index.size(), false);
    auto addTo = [](NodeSet& set, const Nodes& nodes) {
        for (const NodeEntry* n : nodes) set[n->slot] = true;
    };
    addTo(all, displacementNodes);
    addTo(all, colorNodes);
    addTo(all, probeNodes);
    const Nodes emitted = inOrder(all, order);
    for (const NodeEntry* n : emitted) result.emittedNodes.push_back(n->id);

    // The schedules (the value and jet forms of a function share one), and a slot in the Perlin
    // uniform arrays for each node that is in a batch anywhere, in order of first appearance.
    const Schedule displacementSteps = schedule(displacementNodes, index.size()), colorSteps = schedule(colorNodes, index.size()),
                   probeSteps = schedule(probeNodes, index.size());
    std::vector<int> perlinSlots(index.size(), -1);
    Nodes batched;
    for (const Schedule* steps : {&displacementSteps, &colorSteps, &probeSteps})
        for (const Step& step : *steps)
            if (step.kind == Step::PerlinBatch)
                for (const NodeEntry* n : step.nodes)
                    if (perlinSlots[n->slot] < 0) {
                        perlinSlots[n->slot] = static_cast<int>(batched.size());
                        batched.push_back(n);
                    }

    Emitter e(index, validated);
    e.setPerlinSlots(perlinSlots);
    e.resumeGlue();
    // One include per node type used, sorted, so the text never depends on graph order.
    std::set<std::string_view> types;
    for (const NodeEntry* n : emitted) types.insert(n->def->type);
    e.line(glsl::includeLine("lib/jet.glsl"));  // the jet functions' constants need it even without nodes
    for (std::string_view type : types) e.line(glsl::includeLine("nodes/" + std::string(type) + ".glsl"));
    if (!batched.empty()) e.line(glsl::includeLine("lib/fractal.glsl"));  // a batch may hold only noise nodes
    e.resumeGlue();
    if (!batched.empty())
        for (const auto& a : Emitter::kPerlinArrays)
            e.line(std::string("uniform ") + a.glslType + " " + a.uniform + "[" + std::to_string(batched.size()) + "];");

    int unit = 0;
    Nodes declared = emitted;  // and the output node: its unlinked inputs read inline values
    if (std::find(emitted.begin(), emitted.end(), &index.at(out)) == emitted.end()) declared.push_back(&index.at(out));
    for (const NodeEntry* n : declared) {
        const NodeId id = n->id;
        const NodeDef& def = *n->def;
        for (std::size_t p = 0; p < def.params.size(); ++p) {
            const ParamDef& param = def.params[p];
            if (param.type == ParamType::String || Emitter::isSpecialised(def, p) ||
                (param.inputValue && n->inputs[static_cast<std::size_t>(def.inputIndex(param.name))].node))
                continue;  // text never reaches GLSL; constants are literals; a linked input's inline value is not read
            std::string name;
            e.appendParamUniform(name, *n, p);
            UniformBinding u{name, glsl::typeName(param.type), id, param.name, param.type};
            if (e.perlinSlot(*n) < 0) {  // else an element of a Perlin array, declared above
                e.beginNodeLine(id).append("uniform ").append(u.glslType).append(" ").append(u.name).append(";");
                e.endNodeLine();
            }
            result.uniforms.push_back(std::move(u));
        }
        if (def.readsImage) {
            SamplerBinding s{samplerName(id), id, graph.param(*n->node, "path").text, unit++};
            e.nodeLine(id, "uniform sampler2D " + s.name + ";");
            result.samplers.push_back(std::move(s));
        }
    }

    e.function("float relevo_displacement" + std::string(kArguments), displacementSteps, e.outputInput("displacement"));
    e.function("vec3 relevo_displacementJet" + std::string(kJetArguments), displacementSteps,
               e.outputInput("displacement", Flavour::Jet), Flavour::Jet);
    e.function("vec3 relevo_baseColor" + std::string(kArguments), colorSteps, e.outputInput("base_color"));
    // relevo_probe (and its jet) always exists, so one evaluation program serves both: by default it is
    // the displacement.
    for (Flavour flavour : {Flavour::Value, Flavour::Jet}) {
        const bool jet = flavour == Flavour::Jet;
        auto pad = jet ? glsl::padJetToVec3 : glsl::padToVec3;
        const std::string signature =
            jet ? "mat3 relevo_probeJet" + std::string(kJetArguments) : "vec3 relevo_probe" + std::string(kArguments);
        if (!options.probe) {
            e.function(signature, {}, pad(jet ? "relevo_displacementJet(posObject, uv, normalObject)"
                                              : "relevo_displacement(posObject, uv, normalObject)", PinType::Float));
            continue;
        }
        std::string value = jet ? "mat3(0.0)" : "vec3(0.0)";
        if (const NodeEntry* probed = index.find(options.probe->node)) {
            const NodeDef& def = *probed->def;
            const int o = def.outputIndex(options.probe->pin);
            if (o >= 0)
                value = pad(outputName(probed->id, o, flavour), probed->pinType(def.outputs[static_cast<std::size_t>(o)]));
            else if (probed->id == out && def.inputIndex(options.probe->pin) >= 0)
                value = pad(e.outputInput(options.probe->pin, flavour),
                            def.inputs[static_cast<std::size_t>(def.inputIndex(options.probe->pin))].type);
        }
        e.function(signature, probeSteps, value, flavour);
    }
    result.code = std::move(e).text();
    return result;
}

}  // namespace relevo
