// The layout pass of core/export_layout.h: read each stage's global declarations
// (core/glsl_declarations.h), assign locations and bindings for the whole program, then edit the
// texts in place (insertions and removals only, so comments and line structure stay).
#include "core/export_layout.h"

#include <algorithm>
#include <optional>

#include "core/glsl_declarations.h"

namespace relevo {
namespace {

enum class Stage { Vertex, TessControl, TessEvaluation, Fragment, Compute };
constexpr Stage kStages[] = {Stage::Vertex, Stage::TessControl, Stage::TessEvaluation, Stage::Fragment, Stage::Compute};

std::string_view stageName(Stage s) {
    switch (s) {
        case Stage::Vertex: return "vertex";
        case Stage::TessControl: return "tessellation control";
        case Stage::TessEvaluation: return "tessellation evaluation";
        case Stage::Fragment: return "fragment";
        case Stage::Compute: return "compute";
    }
    return "?";
}

std::string& stageText(StageSources& s, Stage stage) {
    switch (stage) {
        case Stage::Vertex: return s.vertex;
        case Stage::TessControl: return s.tessControl;
        case Stage::TessEvaluation: return s.tessEvaluation;
        case Stage::Fragment: return s.fragment;
        case Stage::Compute: return s.compute;
    }
    return s.compute;
}

Diagnostic layoutError(Stage stage, int line, const std::string& what) {
    return Diagnostic::error(ErrorCode::Internal, "export layout: " + std::string(stageName(stage)) + " stage, line " + std::to_string(line) + ": " + what);
}

bool isOpaque(const std::string& type) {
    for (std::string_view prefix : {"sampler", "isampler", "usampler", "image", "iimage", "uimage", "texture", "itexture", "utexture"})
        if (type.rfind(prefix, 0) == 0) return true;
    return type == "atomic_uint";
}

// std140 alignment and size of a non-array member, or nullopt for a type the pass does not know.
struct Std140 {
    int align = 0, size = 0;
};
std::optional<Std140> std140Of(const std::string& type) {
    if (type == "float" || type == "int" || type == "uint" || type == "bool") return Std140{4, 4};
    if (type == "double") return Std140{8, 8};
    if (type.size() == 4 && (type.rfind("vec", 0) == 0)) {
        const int n = type[3] - '0';
        if (n >= 2 && n <= 4) return Std140{n == 2 ? 8 : 16, 4 * n};
    }
    if (type.size() == 5 && (type[0] == 'i' || type[0] == 'u' || type[0] == 'b' || type[0] == 'd') && type.compare(1, 3, "vec") == 0) {
        const int n = type[4] - '0';
        if (n < 2 || n > 4) return std::nullopt;
        const int scalar = type[0] == 'd' ? 8 : 4;
        return Std140{n == 2 ? 2 * scalar : 4 * scalar, n * scalar};
    }
    if (type.rfind("mat", 0) == 0) {  // matC or matCxR of floats: C columns, each aligned as a vec4
        const int columns = type.size() >= 4 ? type[3] - '0' : 0;
        const bool square = type.size() == 4;
        const bool rect = type.size() == 6 && type[4] == 'x' && type[5] >= '2' && type[5] <= '4';
        if (columns >= 2 && columns <= 4 && (square || rect)) return Std140{16, 16 * columns};
    }
    return std::nullopt;
}

int roundUp(int value, int multiple) { return (value + multiple - 1) / multiple * multiple; }

struct Edit {
    std::size_t at = 0, erase = 0;
    std::string insert;
};

void applyEdits(std::string& text, std::vector<Edit> edits) {
    // From the end, so offsets stay valid; at one offset a removal before an insertion (the Vulkan
    // block goes where the first removed uniform stood).
    std::stable_sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.at != b.at ? a.at > b.at : a.erase > b.erase; });
    for (const Edit& e : edits) text.replace(e.at, e.erase, e.insert);
}

std::string joined(const std::vector<std::string>& parts, std::string_view separator) {
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : std::string(separator)) + p;
    return out;
}

// Adds layout entries to a declaration: one entry list per declarator (a declaration of several
// names is split into one declaration each, since their locations differ).
Status addLayout(Stage stage, const GlslGlobalDeclaration& d, const std::vector<std::vector<std::string>>& entries, std::vector<Edit>& edits) {
    if (d.declarators.size() == 1) {
        if (entries[0].empty()) return {};
        if (d.hasLayout)
            edits.push_back({d.layoutClose, 0, ", " + joined(entries[0], ", ")});
        else
            edits.push_back({d.begin, 0, "layout(" + joined(entries[0], ", ") + ") "});
        return {};
    }
    std::string text;
    for (std::size_t i = 0; i < d.declarators.size(); ++i) {
        const GlslDeclarator& v = d.declarators[i];
        if (v.hasInitializer) return layoutError(stage, d.line, "a declaration of several names with an initializer");
        std::vector<std::string> layout = entries[i];
        if (d.hasLayout) layout.insert(layout.begin(), d.layoutText);
        if (!layout.empty()) text += "layout(" + joined(layout, ", ") + ") ";
        text += joined(d.qualifiers, " ") + " " + d.type + " " + v.name;
        if (v.isArray) text += "[" + (v.arraySize ? std::to_string(*v.arraySize) : std::string()) + "]";
        text += i + 1 < d.declarators.size() ? "; " : ";";
    }
    edits.push_back({d.begin, d.end - d.begin, text});
    return {};
}

// Lowest-first allocation of consecutive slots: fixed ones where they are, the rest in order.
struct Slot {
    std::string name;
    int count = 1;
    std::optional<int> fixed;
};
Result<std::map<std::string, int>> allocate(const std::vector<Slot>& slots, const std::string& what) {
    std::vector<bool> used;
    auto free = [&](int at, int count) {
        for (int i = at; i < at + count; ++i)
            if (i < static_cast<int>(used.size()) && used[static_cast<std::size_t>(i)]) return false;
        return true;
    };
    auto take = [&](int at, int count) {
        if (static_cast<int>(used.size()) < at + count) used.resize(static_cast<std::size_t>(at + count), false);
        for (int i = at; i < at + count; ++i) used[static_cast<std::size_t>(i)] = true;
    };
    std::map<std::string, int> out;
    for (const Slot& s : slots)
        if (s.fixed) {
            if (!free(*s.fixed, s.count))
                return Diagnostic::error(ErrorCode::Internal, "export layout: " + what + " " + std::to_string(*s.fixed) + " of " + s.name + " is taken twice");
            take(*s.fixed, s.count);
            out[s.name] = *s.fixed;
        }
    for (const Slot& s : slots)
        if (!s.fixed) {
            int at = 0;
            while (!free(at, s.count)) ++at;
            take(at, s.count);
            out[s.name] = at;
        }
    return out;
}

struct StageDecls {
    Stage stage;
    std::vector<GlslGlobalDeclaration> decls;
    std::vector<Edit> edits;
};

// One program-wide variable: a uniform or sampler, with the type every stage must agree on.
struct Global {
    std::string type;
    int arraySize = 0;
    std::optional<int> fixed;
    bool initialised = false;
};

Status collectGlobal(std::map<std::string, Global>& into, const StageDecls& s, const GlslGlobalDeclaration& d, const GlslDeclarator& v,
                     const char* key) {
    Global g{d.type, v.arraySize.value_or(0), d.declarators.size() == 1 ? d.layoutValue(key) : std::nullopt, v.hasInitializer};
    if (v.isArray && !v.arraySize) return layoutError(s.stage, d.line, "uniform " + v.name + " is an unsized array");
    auto [it, inserted] = into.emplace(v.name, g);
    if (inserted) return {};
    if (it->second.type != g.type || it->second.arraySize != g.arraySize)
        return layoutError(s.stage, d.line, "uniform " + v.name + " has another type in another stage");
    if (!it->second.fixed) it->second.fixed = g.fixed;
    if (g.fixed && *g.fixed != *it->second.fixed) return layoutError(s.stage, d.line, v.name + " has two " + key + "s");
    return {};
}

// Whether an in/out of this stage carries an outer per-vertex array (tessellation stages).
bool perVertexArray(Stage stage, const GlslGlobalDeclaration& d) {
    if (d.has("patch")) return false;
    return (stage == Stage::TessControl) || (stage == Stage::TessEvaluation && d.has("in"));
}

// Assigns the locations of one interface: the producer's outputs and the consumer's inputs (either
// may be absent: vertex inputs, fragment outputs), matched by name.
Status layOutInterface(StageDecls* producer, StageDecls* consumer) {
    struct Member {
        StageDecls* stage;
        const GlslGlobalDeclaration* decl;
    };
    std::map<std::string, std::vector<Member>> byName;
    std::map<std::string, Slot> slots;
    std::map<std::string, bool> isPatch;
    for (auto [s, direction] : {std::pair{producer, "out"}, std::pair{consumer, "in"}}) {
        if (!s) continue;
        for (const GlslGlobalDeclaration& d : s->decls) {
            if (d.isBlock || !d.has(direction) || d.has("uniform")) continue;
            for (const GlslDeclarator& v : d.declarators) {
                const int each = locationsOf(d.type);
                if (each == 0) return layoutError(s->stage, d.line, std::string(direction) + " variable " + v.name + " has a type the pass does not know");
                int count = each;
                if (v.isArray && !perVertexArray(s->stage, d)) {
                    if (!v.arraySize) return layoutError(s->stage, d.line, v.name + " is an unsized array");
                    count *= *v.arraySize;
                }
                const std::optional<int> fixed = d.declarators.size() == 1 ? d.layoutValue("location") : std::nullopt;
                Slot& slot = slots[v.name];
                slot.name = v.name;
                slot.count = std::max(slot.count, count);
                if (fixed && slot.fixed && *fixed != *slot.fixed) return layoutError(s->stage, d.line, v.name + " has two locations");
                if (fixed) slot.fixed = fixed;
                isPatch[v.name] = d.has("patch");
                byName[v.name].push_back({s, &d});
            }
        }
    }
    const bool fragmentOutputs = producer && producer->stage == Stage::Fragment;
    std::vector<Slot> ordered;
    for (bool patch : {false, true})
        for (const auto& [name, slot] : slots)
            if (isPatch[name] == patch) ordered.push_back(slot);
    if (fragmentOutputs && std::count_if(ordered.begin(), ordered.end(), [](const Slot& s) { return !s.fixed; }) > 1)
        return layoutError(Stage::Fragment, byName.begin()->second[0].decl->line, "more than one fragment output without a location");
    auto locations = allocate(ordered, "location");
    if (!locations) return std::move(locations).error();
    // One edit per declaration, with an entry for each of its declarators.
    std::map<const GlslGlobalDeclaration*, StageDecls*> owners;
    for (const auto& [name, members] : byName)
        for (const Member& m : members) owners[m.decl] = m.stage;
    for (const auto& [decl, stage] : owners) {
        std::vector<std::vector<std::string>> entries;
        for (const GlslDeclarator& v : decl->declarators) {
            entries.emplace_back();
            if (!(decl->declarators.size() == 1 && decl->layoutValue("location")))
                entries.back().push_back("location = " + std::to_string(locations->at(v.name)));
        }
        if (Status added = addLayout(stage->stage, *decl, entries, stage->edits); !added) return added;
    }
    return {};
}

// Where the Vulkan uniform block goes: after the #version line and the #extension lines after it.
Result<std::size_t> headerEnd(Stage stage, const std::string& text) {
    std::size_t at = text.find("#version");
    if (at == std::string::npos) return layoutError(stage, 1, "no #version line");
    for (;;) {
        const std::size_t next = text.find('\n', at);
        if (next == std::string::npos) return text.size();
        at = next + 1;
        if (text.compare(at, 10, "#extension") != 0) return at;
    }
}

}  // namespace

int locationsOf(const std::string& type) {
    if (isOpaque(type)) return 0;
    const std::optional<Std140> layout = std140Of(type);
    if (!layout) return 0;
    if (type.rfind("mat", 0) == 0) return type[3] - '0';
    return type[0] == 'd' && layout->size > 16 ? 2 : 1;
}

Result<LaidOutProgram> layOutProgram(const StageSources& sources, LayoutFlavour flavour, const std::map<std::string, int>& samplerUnits) {
    LaidOutProgram result;
    result.stages = sources;
    const bool vulkan = flavour == LayoutFlavour::Vulkan;
    std::vector<StageDecls> stages;
    for (Stage stage : kStages) {
        const std::string& text = stageText(result.stages, stage);
        if (text.empty()) continue;
        auto decls = globalDeclarations(text);
        if (!decls) return Diagnostic::error(ErrorCode::Internal, "export layout: " + std::string(stageName(stage)) + " stage: " + decls.error().message);
        stages.push_back({stage, std::move(*decls), {}});
    }

    // Uniforms and samplers, program-wide by name.
    std::map<std::string, Global> uniforms, samplers;
    for (const StageDecls& s : stages)
        for (const GlslGlobalDeclaration& d : s.decls) {
            if (d.isBlock) {
                if (!vulkan && d.has("buffer") && d.layoutValue("binding")) continue;  // a storage buffer with its binding
                return layoutError(s.stage, d.line, "interface block " + d.type + " is not handled");
            }
            if (!d.has("uniform")) continue;
            for (const GlslDeclarator& v : d.declarators)
                if (Status ok = collectGlobal(isOpaque(d.type) ? samplers : uniforms, s, d, v, isOpaque(d.type) ? "binding" : "location"); !ok)
                    return ok.error();
        }

    // Samplers: a binding the text gives, else the renderer's unit, else the lowest free one.
    std::vector<Slot> samplerSlots;
    for (const auto& [name, g] : samplers) {
        Slot slot{name, std::max(1, g.arraySize), g.fixed};
        if (!slot.fixed)
            if (auto unit = samplerUnits.find(name); unit != samplerUnits.end()) slot.fixed = unit->second;
        samplerSlots.push_back(slot);
    }
    auto bindings = allocate(samplerSlots, "binding");
    if (!bindings) return std::move(bindings).error();
    for (const auto& [name, g] : samplers) result.samplers.push_back({name, g.type, bindings->at(name)});
    std::sort(result.samplers.begin(), result.samplers.end(), [](const LaidOutSampler& a, const LaidOutSampler& b) { return a.binding < b.binding; });

    // Non-opaque uniforms: locations (OpenGL) or the members of one std140 block (Vulkan).
    std::map<std::string, int> locations;
    if (!vulkan) {
        std::vector<Slot> slots;
        for (const auto& [name, g] : uniforms) {
            const int each = locationsOf(g.type);
            if (each == 0) return Diagnostic::error(ErrorCode::Internal, "export layout: uniform " + name + " has a type the pass does not know: " + g.type);
            slots.push_back({name, each * std::max(1, g.arraySize), g.fixed});
        }
        auto allocated = allocate(slots, "location");
        if (!allocated) return std::move(allocated).error();
        locations = std::move(*allocated);
        for (const auto& [name, g] : uniforms) result.uniforms.push_back({name, g.type, g.arraySize, locations.at(name), -1});
        std::sort(result.uniforms.begin(), result.uniforms.end(), [](const LaidOutUniform& a, const LaidOutUniform& b) { return a.location < b.location; });
    } else if (!uniforms.empty()) {
        struct Member {
            std::string name;
            const Global* global;
            Std140 layout;
        };
        std::vector<Member> members;
        for (const auto& [name, g] : uniforms) {
            std::optional<Std140> layout = std140Of(g.type);
            if (!layout) return Diagnostic::error(ErrorCode::Internal, "export layout: uniform " + name + " has a type the pass does not know: " + g.type);
            if (g.initialised) return Diagnostic::error(ErrorCode::Internal, "export layout: uniform " + name + " has an initializer, which a Vulkan block cannot hold");
            if (g.arraySize > 0) *layout = {16, g.arraySize * roundUp(layout->size, 16)};  // std140: array elements padded to vec4
            members.push_back({name, &g, *layout});
        }
        std::stable_sort(members.begin(), members.end(), [](const Member& a, const Member& b) { return a.layout.align > b.layout.align; });
        int offset = 0;
        std::string block = "layout(std140, set = " + std::to_string(kVulkanUniformSet) + ", binding = " + std::to_string(kVulkanUniformBinding) +
                            ") uniform " + kVulkanUniformBlock + " {  // every loose uniform of the program, the same block in each stage\n";
        for (const Member& m : members) {
            offset = roundUp(offset, m.layout.align);
            const int stride = m.global->arraySize > 0 ? m.layout.size / m.global->arraySize : 0;
            result.uniforms.push_back({m.name, m.global->type, m.global->arraySize, -1, offset, stride});
            block += "    " + m.global->type + " " + m.name + (m.global->arraySize ? "[" + std::to_string(m.global->arraySize) + "]" : "") +
                     ";  // std140 offset " + std::to_string(offset) + "\n";
            offset += m.layout.size;
        }
        result.blockSize = roundUp(offset, 16);
        block += "};\n";
        for (StageDecls& s : stages) {
            auto at = headerEnd(s.stage, stageText(result.stages, s.stage));
            if (!at) return std::move(at).error();
            s.edits.push_back({*at, 0, block});
        }
    }

    // The declarations' edits.
    for (StageDecls& s : stages)
        for (const GlslGlobalDeclaration& d : s.decls) {
            if (d.isBlock || !d.has("uniform")) continue;
            std::vector<std::vector<std::string>> entries;
            const bool opaque = isOpaque(d.type);
            if (vulkan && !opaque) {
                s.edits.push_back({d.begin, d.end - d.begin, ""});
                continue;
            }
            for (const GlslDeclarator& v : d.declarators) {
                entries.emplace_back();
                const bool single = d.declarators.size() == 1;
                if (opaque) {
                    if (vulkan && !(single && d.layoutValue("set"))) entries.back().push_back("set = " + std::to_string(kVulkanSamplerSet));
                    if (!(single && d.layoutValue("binding"))) entries.back().push_back("binding = " + std::to_string(bindings->at(v.name)));
                } else if (!(single && d.layoutValue("location"))) {
                    entries.back().push_back("location = " + std::to_string(locations.at(v.name)));
                }
            }
            if (Status added = addLayout(s.stage, d, entries, s.edits); !added) return added.error();
        }

    // Stage inputs and outputs, interface by interface in pipeline order.
    std::vector<StageDecls*> pipeline;
    for (StageDecls& s : stages)
        if (s.stage != Stage::Compute) pipeline.push_back(&s);
    if (!pipeline.empty()) {
        if (pipeline.front()->stage == Stage::Vertex)
            if (Status ok = layOutInterface(nullptr, pipeline.front()); !ok) return ok.error();
        for (std::size_t i = 0; i + 1 < pipeline.size(); ++i)
            if (Status ok = layOutInterface(pipeline[i], pipeline[i + 1]); !ok) return ok.error();
        if (Status ok = layOutInterface(pipeline.back(), nullptr); !ok) return ok.error();
    }

    // Vulkan's names for the vertex and instance numbers (see the header for firstInstance).
    if (vulkan)
        for (StageDecls& s : stages)
            for (auto [from, to] : {std::pair{"gl_VertexID", "gl_VertexIndex"}, std::pair{"gl_InstanceID", "gl_InstanceIndex"}})
                for (std::size_t at : identifierOffsets(stageText(result.stages, s.stage), from)) s.edits.push_back({at, std::string_view(from).size(), to});

    for (StageDecls& s : stages) applyEdits(stageText(result.stages, s.stage), std::move(s.edits));
    return result;
}

}  // namespace relevo
