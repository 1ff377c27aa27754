// GLSL generation in passes: prune → order → name → emit, then template assembly and log mapping.
#include "core/glsl_generator.h"

#include <algorithm>
#include <charconv>
#include <iterator>
#include <regex>
#include <set>
#include <span>
#include <sstream>
#include <string_view>

#include "core/glsl_syntax.h"
#include "core/shader_library.h"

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

// [SECTION] Pass 3: name — every identifier from node ids and definition indices only. Names are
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

// [SECTION] Pass 4: emit. Lines are written straight into the output, piece by piece.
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
    // it), the inputs (withInputs), the parameters' uniforms and the image's sampler.
    void appendInputsAndParams(Arguments& args, const NodeEntry& n, Flavour flavour, bool withInputs) const {
        const NodeDef& def = *n.def;
        if (def.readsSurfacePoint) {
            args.next() += "posObject";
            args.next() += "uv";
            args.next() += "normalObject";
        }
        if (withInputs)
            for (std::size_t i = 0; i < def.inputs.size(); ++i) appendInputExpression(args.next(), n, i, flavour);
        for (std::size_t p = 0; p < def.params.size(); ++p)
            if (def.params[p].type != ParamType::String) appendUniformName(args.next(), n.id, static_cast<int>(p));
        if (def.readsImage) appendSamplerName(args.next(), n.id);
    }
    std::string inputsAndParams(const NodeEntry& n, Flavour flavour, bool withInputs) const {
        std::string text;
        Arguments args(text);
        appendInputsAndParams(args, n, flavour, withInputs);
        return text;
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
        out += flavour == Flavour::Jet ? glsl::jetLiteral(to, pin.constant) : glsl::literal(to, pin.constant);
    }

    // The value linked into an input of the output node, or its fallback.
    std::string outputInput(const std::string& pinName, Flavour flavour = Flavour::Value) const {
        const NodeEntry& out = index_.at(validated_.outputNode);
        std::string text;
        appendInputExpression(text, out, static_cast<std::size_t>(out.def->inputIndex(pinName)), flavour);
        return text;
    }

    void function(const std::string& signature, const Nodes& nodes, const std::string& result,
                  Flavour flavour = Flavour::Value) {
        line(signature + " {");
        emitScheduled(nodes, flavour);
        line("    return " + result + ";");
        line("}");
    }

    std::string text() && { return std::move(out_); }

    // [SECTION] Octave groups. Nodes go out in topological order, except that the fractal nodes
    // (NodeDef::octaveLoop) wait until no other node can go, and then every fractal node whose inputs
    // are ready runs its octaves in one shared loop. The loops in a function are then as many as the
    // graph's fractal nodes are deep, not as many as they are: a long sequence of loops is what makes
    // Mesa's LLVM back end (loop strength reduction over scalar evolution) take exponential time.
    void emitScheduled(const Nodes& nodes, Flavour flavour) {
        NodeSet done(index_.size(), false);
        Nodes pending = nodes;
        auto ready = [&](const NodeEntry* n) {
            for (const Source& s : n->inputs)
                if (s.node && !done[s.node->slot]) return false;
            return true;
        };
        while (!pending.empty()) {
            Nodes group, rest;
            bool progressed = false;
            for (const NodeEntry* n : pending) {
                if (ready(n) && !n->def->octaveLoop) {
                    emitCall(*n, flavour);
                    done[n->slot] = true;
                    progressed = true;
                } else {
                    rest.push_back(n);
                }
            }
            pending = rest;
            if (progressed) continue;  // more plain nodes may be ready now
            rest.clear();
            for (const NodeEntry* n : pending) (ready(n) ? group : rest).push_back(n);
            octaveGroup(group, flavour);
            for (const NodeEntry* n : group) done[n->slot] = true;
            pending = rest;
        }
    }

    void octaveGroup(const Nodes& group, Flavour flavour) {
        const char* state = flavour == Flavour::Jet ? "RelevoOctaveJets" : "RelevoOctaves";
        auto stateName = [](NodeId id) { return "o" + std::to_string(id); };
        for (const NodeEntry* n : group)
            nodeLine(n->id, "    " + std::string(state) + " " + stateName(n->id) + "; " + nodeFunction(*n->def, "_begin", flavour) +
                                "(" + inputsAndParams(*n, flavour, false) + ", " + stateName(n->id) + ");");
        line("    {");
        line("        int octaves = 0;");
        for (const NodeEntry* n : group)
            nodeLine(n->id, "        octaves = max(octaves, " + uniformName(n->id, n->def->paramIndex("octaves")) + ");");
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

    Emitter e(index, validated);
    e.resumeGlue();
    // One include per node type used, sorted, so the text never depends on graph order.
    std::set<std::string_view> types;
    for (const NodeEntry* n : emitted) types.insert(n->def->type);
    e.line(glsl::includeLine("lib/jet.glsl"));  // the jet functions' constants need it even without nodes
    for (std::string_view type : types) e.line(glsl::includeLine("nodes/" + std::string(type) + ".glsl"));
    e.resumeGlue();

    int unit = 0;
    for (const NodeEntry* n : emitted) {
        const NodeId id = n->id;
        const NodeDef& def = *n->def;
        for (std::size_t p = 0; p < def.params.size(); ++p) {
            const ParamDef& param = def.params[p];
            if (param.type == ParamType::String) continue;
            UniformBinding u{uniformName(id, static_cast<int>(p)), glsl::typeName(param.type), id, param.name, param.type};
            e.beginNodeLine(id).append("uniform ").append(u.glslType).append(" ").append(u.name).append(";");
            e.endNodeLine();
            result.uniforms.push_back(std::move(u));
        }
        if (def.readsImage) {
            SamplerBinding s{samplerName(id), id, graph.param(*n->node, "path").text, unit++};
            e.nodeLine(id, "uniform sampler2D " + s.name + ";");
            result.samplers.push_back(std::move(s));
        }
    }

    e.function("float relevo_displacement" + std::string(kArguments), displacementNodes, e.outputInput("displacement"));
    e.function("vec3 relevo_displacementJet" + std::string(kJetArguments), displacementNodes,
               e.outputInput("displacement", Flavour::Jet), Flavour::Jet);
    e.function("vec3 relevo_baseColor" + std::string(kArguments), colorNodes, e.outputInput("base_color"));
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
        e.function(signature, probeNodes, value, flavour);
    }
    result.code = std::move(e).text();
    return result;
}

// [SECTION] Template assembly
std::string_view spacingName(TessSpacing s) {
    switch (s) {
        case TessSpacing::Equal: return "equal";
        case TessSpacing::FractionalEven: return "fractional_even";
        case TessSpacing::FractionalOdd: return "fractional_odd";
    }
    return "equal";
}

std::string_view noiseLookupName(NoiseLookup l) {
    switch (l) {
        case NoiseLookup::ConstArray: return "const_array";
        case NoiseLookup::Texture1D: return "texture_1d";
        case NoiseLookup::Texture2D: return "texture_2d";
    }
    return "texture_2d";
}

std::string_view normalSourceName(NormalSource n) {
    switch (n) {
        case NormalSource::FiniteDifferences: return "differences";
        case NormalSource::NormalMap: return "map";
        case NormalSource::Analytic: return "analytic";
    }
    return "analytic";
}

std::string_view pomHeightSourceName(PomHeightSource p) { return p == PomHeightSource::Graph ? "graph" : "baked"; }

std::optional<NoiseLookup> parseNoiseLookup(std::string_view name) {
    for (NoiseLookup l : kNoiseLookups)
        if (noiseLookupName(l) == name) return l;
    return std::nullopt;
}

std::string_view programName(ProgramKind k) {
    switch (k) {
        case ProgramKind::Tessellated: return "tessellated";
        case ProgramKind::Pom: return "pom";
        case ProgramKind::Bake: return "bake";
        case ProgramKind::Eval: return "eval";
    }
    return "?";
}

namespace {

// [SECTION] Relevo pragmas, recognised by plain scanning: std::regex on every line of every stage
// used to be most of the assembly time.
enum class PragmaKind { None, Include, Material, Choice };
struct Pragma {
    PragmaKind kind = PragmaKind::None;
    std::string_view argument;  // the included file, or the choice (spacing, noise_lookup, normals, pom_height)
};

// What \s matches (the "C" locale's spaces).
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

// Reads a line as `#pragma relevo include "file"` (file of [A-Za-z0-9_./]), `#pragma relevo material`
// or `#pragma relevo spacing|noise_lookup|normals|pom_height`, with blanks around and between the
// words; any other line is kind None and stays as it is.
Pragma parsePragma(std::string_view line) {
    std::size_t i = 0;
    auto skipBlanks = [&] {
        const std::size_t start = i;
        while (i < line.size() && isBlank(line[i])) ++i;
        return i > start;
    };
    auto word = [&](std::string_view w) {
        if (line.substr(i, w.size()) != w) return false;
        i += w.size();
        return true;
    };
    skipBlanks();
    if (!word("#pragma") || !skipBlanks() || !word("relevo") || !skipBlanks()) return {};
    if (word("include")) {
        if (!skipBlanks() || !word("\"")) return {};
        const std::size_t start = i;
        auto fileChar = [](char c) {
            return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '/';
        };
        while (i < line.size() && fileChar(line[i])) ++i;
        const std::string_view file = line.substr(start, i - start);
        if (file.empty() || !word("\"")) return {};
        skipBlanks();
        return i == line.size() ? Pragma{PragmaKind::Include, file} : Pragma{};
    }
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    const std::string_view name = line.substr(start, i - start);
    skipBlanks();
    if (i != line.size()) return {};
    if (name == "material") return {PragmaKind::Material, {}};
    if (name == "spacing" || name == "noise_lookup" || name == "normals" || name == "pom_height") return {PragmaKind::Choice, name};
    return {};
}

// A text cut at its pragmas into runs: plain lines to copy as they are, each run ended by one pragma
// or by the end of the text. Line 1 is a run of its own, since a template's #version line is copied
// whatever it holds. The runs view the text, which must outlive them.
struct Run {
    std::string_view plain;       // whole lines with their '\n' (the text's last line may lack it)
    Pragma pragma;                // kind None: no pragma ends this run
    std::string_view pragmaLine;  // the pragma's line, without '\n'
    int nextLine = 0;             // the number of the line after the pragma
};
using Runs = std::vector<Run>;

Runs splitAtPragmas(std::string_view text) {
    Runs runs;
    if (text.empty()) return runs;
    auto lineAt = [&](std::size_t start) {
        const std::size_t newline = text.find('\n', start);
        return text.substr(start, (newline == std::string_view::npos ? text.size() : newline) - start);
    };
    // Where the line after `line` starts (the text's end after its last line).
    auto nextLineStart = [&](std::string_view line) {
        return std::min(text.size(), static_cast<std::size_t>(line.end() - text.begin()) + 1);
    };
    const std::string_view first = lineAt(0);
    if (const Pragma pragma = parsePragma(first); pragma.kind != PragmaKind::None) runs.push_back({{}, pragma, first, 2});
    else runs.push_back({text.substr(0, nextLineStart(first)), {}, {}, 0});
    // Only lines holding "#pragma" can be pragmas: jump from one to the next instead of reading
    // every line, counting the lines passed on the way for the #line markers.
    std::size_t runStart = nextLineStart(first), counted = runStart;
    int lineNumber = 2;  // of the line starting at `counted`
    for (std::size_t hit = text.find("#pragma", runStart); hit != std::string_view::npos;) {
        const std::size_t lineStart = text.rfind('\n', hit) + 1;  // there is one: line 1 is done
        const std::string_view line = lineAt(lineStart);
        const std::size_t next = nextLineStart(line);
        if (const Pragma pragma = parsePragma(line); pragma.kind != PragmaKind::None) {
            const std::string_view passed = text.substr(counted, lineStart - counted);
            lineNumber += static_cast<int>(std::count(passed.begin(), passed.end(), '\n'));
            counted = lineStart;
            runs.push_back({text.substr(runStart, lineStart - runStart), pragma, line, lineNumber + 1});
            runStart = next;
        }
        hit = text.find("#pragma", next);
    }
    if (runStart < text.size()) runs.push_back({text.substr(runStart), {}, {}, 0});
    return runs;
}

// Every embedded shader file cut into runs, once per process: the texts are static, and a
// function-local static is initialised once even when several threads generate code.
const Runs* embeddedRuns(std::string_view path) {
    static const std::map<std::string, Runs, std::less<>> files = [] {
        std::map<std::string, Runs, std::less<>> split;
        for (const std::string& p : shaderFilePaths()) split.emplace(p, splitAtPragmas(*embeddedShaderFile(p)));
        return split;
    }();
    auto it = files.find(path);
    return it == files.end() ? nullptr : &it->second;
}

// Expands `#pragma relevo include "file"` (each file once per stage), `#pragma relevo material` and
// the variant's choices (`#pragma relevo spacing|noise_lookup|normals|pom_height`), inserting #line
// markers so every line keeps its true origin.
//
// Each text is expanded twice: a first pass only measures it, the second writes it into a string
// reserved at that size. A stage is then one allocation of its exact size: growing strings (and
// the heap trims and page faults that came with them) used to cost more than the expansion itself.
class Assembler {
public:
    Assembler(const MaterialGlsl& material, const ProgramVariant& variant, std::map<int, SourceOrigin>& origins)
        : material_(material), variant_(variant), origins_(origins) {}

    // Expands a text that is not a shipped file (a template when isTemplate: #version first).
    bool unshipped(const std::string& source, bool isTemplate, std::string& out, std::string& error) {
        const Runs runs = splitAtPragmas(source);
        return measureThenWrite([&] { return expandRuns(runs, kMaterialSource, error, isTemplate); }, out);
    }
    bool included(const std::string& path) const { return included_.count(path) != 0; }

    bool stage(const std::string& templatePath, std::string& out, std::string& error) {
        return measureThenWrite([&] { return expandFile(templatePath, SourceOrigin::Kind::Template, error, true); }, out);
    }

private:
    // Runs expand() once measuring, once writing; out is set only when both succeed. The second pass
    // finds the files the first one numbered, so the origins are the same as after one pass.
    template <class Expand>
    bool measureThenWrite(const Expand& expand, std::string& out) {
        included_.clear();
        out_ = nullptr;
        measured_ = 0;
        if (!expand()) return false;
        std::string text;
        text.reserve(measured_);
        included_.clear();
        out_ = &text;
        const bool written = expand();
        out_ = nullptr;
        if (written) out = std::move(text);
        return written;
    }
    void put(std::string_view text) {
        if (out_) *out_ += text;
        else measured_ += text.size();
    }
    // Whole lines, ending the last with '\n' where the text did not.
    void putLines(std::string_view lines) {
        put(lines);
        if (!lines.empty() && lines.back() != '\n') put("\n");
    }
    void putLineMarker(int line, int source) {
        marker_.clear();
        glsl::appendLineMarker(marker_, line, source);
        put(marker_);
    }

    int numberFor(const std::string& file, SourceOrigin::Kind kind) {
        auto [it, added] = numbers_.try_emplace({file, kind}, nextFile_);
        if (added) origins_[nextFile_++] = {kind, file, -1};
        return it->second;
    }

    bool expandFile(const std::string& path, SourceOrigin::Kind kind, std::string& error, bool isTemplate = false) {
        if (!included_.insert(path).second) return true;
        // A file edited in RELEVO_SHADER_DIR is cut anew each time; the embedded ones were cut once.
        const std::optional<std::string> edited = overrides_ ? shaderFileOverride(path) : std::nullopt;
        Runs editedRuns;
        const Runs* runs = nullptr;
        if (edited) {
            editedRuns = splitAtPragmas(*edited);
            runs = &editedRuns;
        } else {
            runs = embeddedRuns(path);
        }
        if (!runs) {
            error = "missing shader file shaders/" + path;
            return false;
        }
        const int source = numberFor(path, kind);
        // An included file starts its own numbering; templates set theirs after the #version line.
        if (!isTemplate) putLineMarker(1, source);
        return expandRuns(*runs, source, error, isTemplate);
    }

    bool expandRuns(const Runs& runs, int source, std::string& error, bool isTemplate) {
        std::size_t r = 0;
        if (isTemplate && !runs.empty()) {
            const Run& version = runs[0];  // line 1 alone: it must stay first
            putLines(version.pragma.kind == PragmaKind::None ? version.plain : version.pragmaLine);
            putLineMarker(2, source);
            r = 1;
        }
        for (; r < runs.size(); ++r) {
            const Run& run = runs[r];
            putLines(run.plain);
            if (run.pragma.kind == PragmaKind::None) continue;
            if (!expandPragma(run.pragma, error)) return false;
            putLineMarker(run.nextLine, source);
        }
        return true;
    }

    bool expandPragma(const Pragma& pragma, std::string& error) {
        switch (pragma.kind) {
            case PragmaKind::Include: return expandFile(std::string(pragma.argument), SourceOrigin::Kind::Library, error);
            case PragmaKind::Choice: return expandFile(choiceFile(pragma.argument), SourceOrigin::Kind::Library, error);
            case PragmaKind::Material: return expandMaterial(error);
            case PragmaKind::None: break;
        }
        return true;
    }

    // The material is cut into runs (and its origins recorded) once, however many stages include it.
    bool expandMaterial(std::string& error) {
        if (!materialRuns_) {
            origins_[kMaterialSource] = {SourceOrigin::Kind::Material, "generated material", -1};
            // In increasing order, so that each goes in at the map's end without a search.
            std::vector<NodeId> nodes = material_.emittedNodes;
            std::sort(nodes.begin(), nodes.end());
            for (NodeId id : nodes) origins_.insert_or_assign(origins_.end(), kNodeSourceBase + id, SourceOrigin{SourceOrigin::Kind::Node, {}, id});
            materialRuns_ = splitAtPragmas(material_.code);
        }
        return expandRuns(*materialRuns_, kMaterialSource, error, false);
    }

    // The file a variant pragma stands for.
    std::string choiceFile(std::string_view pragma) const {
        if (pragma == "spacing") return "spacing/" + std::string(spacingName(variant_.spacing)) + ".glsl";
        if (pragma == "noise_lookup") return "lib/noise_lookup_" + std::string(noiseLookupName(variant_.noise)) + ".glsl";
        if (pragma == "normals") return "normals/" + std::string(normalSourceName(variant_.normals)) + ".glsl";
        return "pom_height/" + std::string(pomHeightSourceName(variant_.pomHeight)) + ".glsl";
    }

    const MaterialGlsl& material_;
    ProgramVariant variant_;
    std::map<int, SourceOrigin>& origins_;
    std::map<std::pair<std::string, SourceOrigin::Kind>, int> numbers_;  // the source number of each file
    std::set<std::string> included_;
    std::optional<Runs> materialRuns_;
    std::string* out_ = nullptr;  // the text being written; null while measuring
    std::size_t measured_ = 0;
    std::string marker_;          // one #line marker, reused
    bool overrides_ = shaderOverridesEnabled();  // RELEVO_SHADER_DIR, read once per program
    int nextFile_ = 0;
};

struct ProgramTemplates {
    const char* vertex;
    const char* tessControl;
    const char* tessEvaluation;
    const char* fragment;
    const char* compute;
};

ProgramTemplates templatesFor(ProgramKind kind) {
    switch (kind) {
        case ProgramKind::Tessellated:
            return {"programs/surface.vert", "programs/surface.tesc", "programs/tessellated.tese", "programs/tessellated.frag", nullptr};
        case ProgramKind::Pom:
            return {"programs/surface.vert", "programs/surface.tesc", "programs/pom.tese", "programs/pom.frag", nullptr};
        case ProgramKind::Bake: return {"programs/fullscreen.vert", nullptr, nullptr, "programs/bake.frag", nullptr};
        case ProgramKind::Eval: return {nullptr, nullptr, nullptr, nullptr, "programs/eval.comp"};
    }
    return {};
}

}  // namespace

std::optional<ShaderProgramSource> assembleProgram(ProgramKind kind, const MaterialGlsl& material, const ProgramVariant& variant,
                                                   std::string& error) {
    ShaderProgramSource program;
    Assembler assembler(material, variant, program.origins);
    const ProgramTemplates t = templatesFor(kind);
    const std::pair<const char*, std::string*> stages[] = {{t.vertex, &program.stages.vertex},
                                                           {t.tessControl, &program.stages.tessControl},
                                                           {t.tessEvaluation, &program.stages.tessEvaluation},
                                                           {t.fragment, &program.stages.fragment},
                                                           {t.compute, &program.stages.compute}};
    for (const auto& [path, out] : stages)
        if (path && !assembler.stage(path, *out, error)) return std::nullopt;
    return program;
}

bool usesNoiseTable(const MaterialGlsl& material, NoiseLookup noise) {
    if (noise == NoiseLookup::ConstArray) return false;
    std::map<int, SourceOrigin> origins;
    ProgramVariant variant;
    variant.noise = noise;
    Assembler assembler(material, variant, origins);
    std::string out, error;
    return assembler.unshipped(material.code, false, out, error) && assembler.included("lib/noise.glsl");
}

std::optional<std::string> assembleStageText(const std::string& text, NoiseLookup noise, std::string& error) {
    const MaterialGlsl none;
    std::map<int, SourceOrigin> origins;
    ProgramVariant variant;
    variant.noise = noise;
    Assembler assembler(none, variant, origins);
    std::string out;
    if (!assembler.unshipped(text, true, out, error)) return std::nullopt;
    return out;
}

// [SECTION] Mapping driver logs back to nodes
std::vector<MappedShaderError> mapShaderLog(const std::string& log, const std::map<int, SourceOrigin>& origins) {
    // Mesa: "0:12(3): error: ...", glslang: "ERROR: 0:12: ...", NVIDIA: "0(12) : error C1008: ...".
    static const std::regex colon(R"((\d{1,9}):(\d{1,10}))");
    static const std::regex paren(R"((\d{1,9})\((\d{1,10})\))");
    std::vector<MappedShaderError> mapped;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::smatch m;
        MappedShaderError e;
        e.message = line;
        if (std::regex_search(line, m, colon) || std::regex_search(line, m, paren)) {
            const long long reported = std::stoll(m[2].str());
            int source = std::stoi(m[1].str());
            // Lines carry their origin too (glsl::lineMarker): trust it when the source number says nothing.
            const long long perSource = glsl::kLinesPerSource;
            // The material's glue may run past 1000 lines: its range ends where the nodes' begin.
            const long long rangeEnd = source == kMaterialSource ? kNodeSourceBase * perSource : (source + 1) * perSource;
            if (reported < source * perSource || reported >= rangeEnd || !origins.count(source)) {
                const long long fromLine = reported / perSource;
                source = fromLine >= kMaterialSource && fromLine < kNodeSourceBase ? kMaterialSource : static_cast<int>(fromLine);
            }
            e.line = static_cast<int>(reported - source * perSource);
            if (auto it = origins.find(source); it != origins.end()) e.origin = it->second;
            else if (source >= kNodeSourceBase) e.origin = {SourceOrigin::Kind::Node, {}, source - kNodeSourceBase};
        }
        mapped.push_back(std::move(e));
    }
    return mapped;
}

}  // namespace relevo
