// GLSL generation in passes: prune → order → name → emit, then template assembly and log mapping.
#include "core/glsl_generator.h"

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include "core/glsl_syntax.h"
#include "core/shader_library.h"

namespace relevo {
namespace {

// [SECTION] Pass 1: prune — the nodes a set of input pins depends on.
std::set<NodeId> upstreamOf(const std::vector<PinRef>& roots, const ValidatedGraph& v) {
    std::set<NodeId> seen;
    std::vector<NodeId> stack;
    for (const PinRef& r : roots)
        if (auto it = v.sourceOf.find(r); it != v.sourceOf.end()) stack.push_back(it->second.node);
    while (!stack.empty()) {
        const NodeId id = stack.back();
        stack.pop_back();
        if (!seen.insert(id).second) continue;
        for (const auto& [to, from] : v.sourceOf)
            if (to.node == id) stack.push_back(from.node);
    }
    return seen;
}

// [SECTION] Pass 2: order — the validated topological order restricted to a set.
std::vector<NodeId> inOrder(const std::set<NodeId>& nodes, const ValidatedGraph& v) {
    std::vector<NodeId> out;
    for (NodeId id : v.order)
        if (nodes.count(id)) out.push_back(id);
    return out;
}

// [SECTION] Pass 3: name — every identifier from node ids and definition indices only.
// What a function computes: values, or jets (values with their derivatives, shaders/lib/jet.glsl).
enum class Flavour { Value, Jet };
std::string outputName(NodeId id, int output, Flavour f = Flavour::Value) {
    std::string name(1, f == Flavour::Jet ? 'j' : 'n');
    name += std::to_string(id);
    name += '_';
    name += std::to_string(output);
    return name;
}
std::string uniformName(NodeId id, int param) { return "u_n" + std::to_string(id) + "_p" + std::to_string(param); }
std::string samplerName(NodeId id) { return "u_n" + std::to_string(id) + "_image"; }

// [SECTION] Pass 4: emit
class Emitter {
public:
    Emitter(const Graph& g, const ValidatedGraph& v) : graph_(g), validated_(v) {}

    void line(const std::string& text) {
        out_ << text << "\n";
        ++glueLine_;
    }
    // Returns to the glue code's own numbering after node-attributed lines.
    void resumeGlue() { out_ << glsl::lineMarker(glueLine_ + 1, kMaterialSource) << "\n"; }
    void nodeLine(NodeId id, const std::string& text) {
        out_ << glsl::lineMarker(1, kNodeSourceBase + id) << "\n" << text << "\n";
        ++glueLine_;
        resumeGlue();
    }

    // Declarations and the call of one node, inside a function whose arguments are
    // posObject, uv and normalObject.
    std::string call(NodeId id, Flavour flavour) const {
        const Node& node = *graph_.findNode(id);
        const NodeDef& def = *findNodeDef(node.type);
        std::string args = inputsAndParams(node, flavour, true);
        std::string decl;
        for (std::size_t o = 0; o < def.outputs.size(); ++o) {
            const std::string name = outputName(id, static_cast<int>(o), flavour);
            decl += declaration(node, o, flavour);
            args += (args.empty() ? "" : ", ") + name;
        }
        return "    " + decl + nodeFunction(def, "", flavour) + "(" + args + ");";
    }

    // The arguments a node's functions take before its outputs: the surface point (where it reads
    // it), the inputs (withInputs), the parameters' uniforms and the image's sampler.
    std::string inputsAndParams(const Node& node, Flavour flavour, bool withInputs) const {
        const NodeDef& def = *findNodeDef(node.type);
        std::string args;
        auto arg = [&](const std::string& a) { args += (args.empty() ? "" : ", ") + a; };
        if (def.readsSurfacePoint) {
            arg("posObject");
            arg("uv");
            arg("normalObject");
        }
        if (withInputs)
            for (const PinDef& pin : def.inputs) arg(inputExpression(node, pin, flavour));
        for (std::size_t p = 0; p < def.params.size(); ++p)
            if (def.params[p].type != ParamType::String) arg(uniformName(node.id, static_cast<int>(p)));
        if (def.readsImage) arg(samplerName(node.id));
        return args;
    }

    std::string declaration(const Node& node, std::size_t output, Flavour flavour) const {
        const PinType type = validated_.pinType(node, findNodeDef(node.type)->outputs[output]);
        return (flavour == Flavour::Jet ? glsl::jetTypeName(type) : glsl::typeName(type)) + " " +
               outputName(node.id, static_cast<int>(output), flavour) + "; ";
    }

    static std::string nodeFunction(const NodeDef& def, const std::string& part, Flavour flavour) {
        return glsl::nodeFunction(def.type) + part + (flavour == Flavour::Jet ? "_jet" : "");
    }

    std::string inputExpression(const Node& node, const PinDef& pin, Flavour flavour) const {
        const PinType to = validated_.pinType(node, pin);
        auto convert = flavour == Flavour::Jet ? glsl::jetConvert : glsl::convert;
        if (auto src = validated_.sourceOf.find({node.id, pin.name}); src != validated_.sourceOf.end()) {
            const Node& from = *graph_.findNode(src->second.node);
            const NodeDef& fromDef = *findNodeDef(from.type);
            const int o = fromDef.outputIndex(src->second.pin);
            const PinType fromType = validated_.pinType(from, fromDef.outputs[static_cast<std::size_t>(o)]);
            return convert(outputName(from.id, o, flavour), fromType, to);
        }
        switch (pin.fallback) {
            case InputDefault::Position: return convert("posObject", PinType::Vec3, to);
            case InputDefault::Normal: return convert("normalObject", PinType::Vec3, to);
            case InputDefault::Uv: return convert("uv", PinType::Vec2, to);
            case InputDefault::Constant:
            case InputDefault::Required: break;
        }
        return flavour == Flavour::Jet ? glsl::jetLiteral(to, pin.constant) : glsl::literal(to, pin.constant);
    }

    // The value linked into an input of the output node, or its fallback.
    std::string outputInput(const std::string& pinName, Flavour flavour = Flavour::Value) const {
        const Node& out = *graph_.findNode(validated_.outputNode);
        const NodeDef& def = *findNodeDef(out.type);
        return inputExpression(out, def.inputs[static_cast<std::size_t>(def.inputIndex(pinName))], flavour);
    }

    void function(const std::string& signature, const std::vector<NodeId>& nodes, const std::string& result,
                  Flavour flavour = Flavour::Value) {
        line(signature + " {");
        emitScheduled(nodes, flavour);
        line("    return " + result + ";");
        line("}");
    }

    std::string text() const { return out_.str(); }

    // [SECTION] Octave groups. Nodes go out in topological order, except that the fractal nodes
    // (NodeDef::octaveLoop) wait until no other node can go, and then every fractal node whose inputs
    // are ready runs its octaves in one shared loop. The loops in a function are then as many as the
    // graph's fractal nodes are deep, not as many as they are: a long sequence of loops is what makes
    // Mesa's LLVM back end (loop strength reduction over scalar evolution) take exponential time.
    void emitScheduled(const std::vector<NodeId>& nodes, Flavour flavour) {
        std::map<NodeId, std::vector<NodeId>> sources;
        for (const auto& [to, from] : validated_.sourceOf) sources[to.node].push_back(from.node);
        std::set<NodeId> done;
        std::vector<NodeId> pending = nodes;
        auto ready = [&](NodeId id) {
            for (NodeId from : sources[id])
                if (!done.count(from)) return false;
            return true;
        };
        auto isFractal = [&](NodeId id) { return findNodeDef(graph_.findNode(id)->type)->octaveLoop; };
        while (!pending.empty()) {
            std::vector<NodeId> group, rest;
            bool progressed = false;
            for (NodeId id : pending) {
                if (ready(id) && !isFractal(id)) {
                    nodeLine(id, call(id, flavour));
                    done.insert(id);
                    progressed = true;
                } else {
                    rest.push_back(id);
                }
            }
            pending = rest;
            if (progressed) continue;  // more plain nodes may be ready now
            rest.clear();
            for (NodeId id : pending) (ready(id) ? group : rest).push_back(id);
            octaveGroup(group, flavour);
            done.insert(group.begin(), group.end());
            pending = rest;
        }
    }

    void octaveGroup(const std::vector<NodeId>& group, Flavour flavour) {
        const char* state = flavour == Flavour::Jet ? "RelevoOctaveJets" : "RelevoOctaves";
        auto stateName = [](NodeId id) { return "o" + std::to_string(id); };
        for (NodeId id : group) {
            const Node& node = *graph_.findNode(id);
            nodeLine(id, "    " + std::string(state) + " " + stateName(id) + "; " +
                             nodeFunction(*findNodeDef(node.type), "_begin", flavour) + "(" +
                             inputsAndParams(node, flavour, false) + ", " + stateName(id) + ");");
        }
        line("    {");
        line("        int octaves = 0;");
        for (NodeId id : group) {
            const Node& node = *graph_.findNode(id);
            const int octavesParam = findNodeDef(node.type)->paramIndex("octaves");
            nodeLine(id, "        octaves = max(octaves, " + uniformName(id, octavesParam) + ");");
        }
        line("        for (int i = 0; i < RELEVO_MAX_OCTAVES; ++i) {");
        line("            if (i >= octaves) break;");
        for (NodeId id : group) {
            const Node& node = *graph_.findNode(id);
            nodeLine(id, "            " + nodeFunction(*findNodeDef(node.type), "_octave", flavour) + "(i, " +
                             inputsAndParams(node, flavour, true) + ", " + stateName(id) + ");");
        }
        line("        }");
        line("    }");
        for (NodeId id : group) {
            const Node& node = *graph_.findNode(id);
            nodeLine(id, "    " + declaration(node, 0, flavour) + nodeFunction(*findNodeDef(node.type), "_end", flavour) + "(" +
                             stateName(id) + ", " + outputName(id, 0, flavour) + ");");
        }
    }

private:
    const Graph& graph_;
    const ValidatedGraph& validated_;
    std::ostringstream out_;
    int glueLine_ = 0;
};

const char* kArguments = "(vec3 posObject, vec2 uv, vec3 normalObject)";
// Jets of the surface point: its position, uv and normal with their derivatives along two tangents.
const char* kJetArguments = "(mat3 posObject, mat3x2 uv, mat3 normalObject)";

}  // namespace

MaterialGlsl generateMaterial(const Graph& graph, const ValidatedGraph& validated, const GenerateOptions& options) {
    MaterialGlsl result;
    const NodeId out = validated.outputNode;
    const std::vector<NodeId> displacementNodes = inOrder(upstreamOf({{out, "displacement"}}, validated), validated);
    const std::vector<NodeId> colorNodes = inOrder(upstreamOf({{out, "base_color"}}, validated), validated);
    std::vector<NodeId> probeNodes;
    if (options.probe) {
        std::set<NodeId> up = upstreamOf({}, validated);
        const Node* probed = graph.findNode(options.probe->node);
        if (probed) {
            std::vector<PinRef> roots;
            for (const PinDef& pin : findNodeDef(probed->type)->inputs) roots.push_back({probed->id, pin.name});
            up = upstreamOf(roots, validated);
            up.insert(probed->id);
        }
        probeNodes = inOrder(up, validated);
    }
    std::set<NodeId> all(displacementNodes.begin(), displacementNodes.end());
    all.insert(colorNodes.begin(), colorNodes.end());
    all.insert(probeNodes.begin(), probeNodes.end());
    result.emittedNodes = inOrder(all, validated);

    Emitter e(graph, validated);
    e.resumeGlue();
    // One include per node type used, sorted, so the text never depends on graph order.
    std::set<std::string> types;
    for (NodeId id : result.emittedNodes) types.insert(graph.findNode(id)->type);
    e.line(glsl::includeLine("lib/jet.glsl"));  // the jet functions' constants need it even without nodes
    for (const std::string& type : types) e.line(glsl::includeLine("nodes/" + findNodeDef(type)->type + ".glsl"));
    e.resumeGlue();

    int unit = 0;
    for (NodeId id : result.emittedNodes) {
        const Node& node = *graph.findNode(id);
        const NodeDef& def = *findNodeDef(node.type);
        for (std::size_t p = 0; p < def.params.size(); ++p) {
            const ParamDef& param = def.params[p];
            if (param.type == ParamType::String) continue;
            UniformBinding u{uniformName(id, static_cast<int>(p)), glsl::typeName(param.type), id, param.name, param.type};
            e.nodeLine(id, "uniform " + u.glslType + " " + u.name + ";");
            result.uniforms.push_back(std::move(u));
        }
        if (def.readsImage) {
            SamplerBinding s{samplerName(id), id, graph.param(node, "path").text, unit++};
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
        if (const Node* probed = graph.findNode(options.probe->node)) {
            const NodeDef& def = *findNodeDef(probed->type);
            const int o = def.outputIndex(options.probe->pin);
            if (o >= 0)
                value = pad(outputName(probed->id, o, flavour), validated.pinType(*probed, def.outputs[static_cast<std::size_t>(o)]));
            else if (probed->id == out && def.inputIndex(options.probe->pin) >= 0)
                value = pad(e.outputInput(options.probe->pin, flavour),
                            def.inputs[static_cast<std::size_t>(def.inputIndex(options.probe->pin))].type);
        }
        e.function(signature, probeNodes, value, flavour);
    }
    result.code = e.text();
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

// Expands `#pragma relevo include "file"` (each file once per stage), `#pragma relevo material` and
// the variant's choices (`#pragma relevo spacing|noise_lookup|normals|pom_height`), inserting #line
// markers so every line keeps its true origin.
class Assembler {
public:
    Assembler(const MaterialGlsl& material, const ProgramVariant& variant, std::map<int, SourceOrigin>& origins)
        : material_(material), variant_(variant), origins_(origins) {}

    // Expands a text that is not a shipped file (a template when isTemplate: #version first).
    bool unshipped(const std::string& source, bool isTemplate, std::string& out, std::string& error) {
        included_.clear();
        std::ostringstream expanded;
        if (!expandText(source, kMaterialSource, expanded, error, isTemplate)) return false;
        out = expanded.str();
        return true;
    }
    bool included(const std::string& path) const { return included_.count(path) != 0; }

    bool stage(const std::string& templatePath, std::string& out, std::string& error) {
        included_.clear();
        std::ostringstream text;
        if (!expandFile(templatePath, SourceOrigin::Kind::Template, text, error, true)) return false;
        out = text.str();
        return true;
    }

private:
    int numberFor(const std::string& file, SourceOrigin::Kind kind) {
        for (const auto& [n, o] : origins_)
            if (o.file == file && o.kind == kind) return n;
        const int n = nextFile_++;
        origins_[n] = {kind, file, -1};
        return n;
    }

    bool expandFile(const std::string& path, SourceOrigin::Kind kind, std::ostringstream& out, std::string& error,
                    bool isTemplate = false) {
        if (!included_.insert(path).second) return true;
        const std::optional<std::string> text = shaderFile(path);
        if (!text) {
            error = "missing shader file shaders/" + path;
            return false;
        }
        const int source = numberFor(path, kind);
        // An included file starts its own numbering; templates set theirs after the #version line.
        if (!isTemplate) out << glsl::lineMarker(1, source) << "\n";
        return expandText(*text, source, out, error, isTemplate);
    }

    bool expandText(const std::string& text, int source, std::ostringstream& out, std::string& error, bool isTemplate) {
        static const std::regex include(R"re(^\s*#pragma\s+relevo\s+include\s+"([A-Za-z0-9_./]+)"\s*$)re");
        static const std::regex material(R"(^\s*#pragma\s+relevo\s+material\s*$)");
        static const std::regex choice(R"(^\s*#pragma\s+relevo\s+(spacing|noise_lookup|normals|pom_height)\s*$)");
        std::istringstream lines(text);
        std::string line;
        int number = 0;
        bool first = true;
        while (std::getline(lines, line)) {
            ++number;
            if (first && isTemplate) {
                out << line << "\n";  // the #version line must stay first
                out << glsl::lineMarker(number + 1, source) << "\n";
                first = false;
                continue;
            }
            first = false;
            std::smatch m;
            if (std::regex_match(line, m, include)) {
                if (!expandFile(m[1].str(), SourceOrigin::Kind::Library, out, error)) return false;
            } else if (std::regex_match(line, m, choice)) {
                if (!expandFile(choiceFile(m[1].str()), SourceOrigin::Kind::Library, out, error)) return false;
            } else if (std::regex_match(line, material)) {
                origins_[kMaterialSource] = {SourceOrigin::Kind::Material, "generated material", -1};
                for (NodeId id : material_.emittedNodes) origins_[kNodeSourceBase + id] = {SourceOrigin::Kind::Node, {}, id};
                if (!expandText(material_.code, kMaterialSource, out, error, false)) return false;
            } else {
                out << line << "\n";
                continue;
            }
            out << glsl::lineMarker(number + 1, source) << "\n";
        }
        return true;
    }

    const MaterialGlsl& material_;
    // The file a variant pragma stands for.
    std::string choiceFile(const std::string& pragma) const {
        if (pragma == "spacing") return "spacing/" + std::string(spacingName(variant_.spacing)) + ".glsl";
        if (pragma == "noise_lookup") return "lib/noise_lookup_" + std::string(noiseLookupName(variant_.noise)) + ".glsl";
        if (pragma == "normals") return "normals/" + std::string(normalSourceName(variant_.normals)) + ".glsl";
        return "pom_height/" + std::string(pomHeightSourceName(variant_.pomHeight)) + ".glsl";
    }

    ProgramVariant variant_;
    std::map<int, SourceOrigin>& origins_;
    std::set<std::string> included_;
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
