// Template assembly: the material spliced into the stage templates of shaders/programs/ with the
// relevo pragmas expanded, and driver logs mapped back through the #line markers (the generator's
// second half, core/glsl_generator.h).
#include <algorithm>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>

#include "core/glsl_generator.h"
#include "core/glsl_syntax.h"
#include "core/shader_library.h"

namespace relevo {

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
        case ProgramKind::Mesh: return "mesh";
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
// or `#pragma relevo spacing|triangle_spacing|noise_lookup|lattice_hash|normals|pom_height|bake_normals`, with blanks around and between the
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
    if (name == "spacing" || name == "triangle_spacing" || name == "noise_lookup" || name == "lattice_hash" || name == "normals" ||
        name == "pom_height" || name == "bake_normals")
        return {PragmaKind::Choice, name};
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
// the variant's choices (`#pragma relevo spacing|noise_lookup|normals|pom_height|bake_normals`), inserting #line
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
        if (pragma == "triangle_spacing") return "spacing/triangles_" + std::string(spacingName(variant_.spacing)) + ".glsl";
        if (pragma == "noise_lookup") return "lib/noise_lookup_" + std::string(noiseLookupName(variant_.noise)) + ".glsl";
        // The lattice hashes' single-entry permutation lookup where the noise lookup has none (lib/lattice_hash.glsl).
        if (pragma == "lattice_hash") return "lib/lattice_hash_" + std::string(noiseLookupName(variant_.noise)) + ".glsl";
        if (pragma == "normals") return "normals/" + std::string(normalSourceName(variant_.normals)) + ".glsl";
        if (pragma == "bake_normals") return variant_.bakeNormals ? "bake/normals.glsl" : "bake/heights.glsl";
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
        case ProgramKind::Mesh:
            return {"programs/mesh.vert", "programs/mesh.tesc", "programs/mesh.tese", "programs/mesh.frag", nullptr};
    }
    return {};
}

}  // namespace

Result<ShaderProgramSource> assembleProgram(ProgramKind kind, const MaterialGlsl& material, const ProgramVariant& variant) {
    ShaderProgramSource program;
    Assembler assembler(material, variant, program.origins);
    const ProgramTemplates t = templatesFor(kind);
    const std::pair<const char*, std::string*> stages[] = {{t.vertex, &program.stages.vertex},
                                                           {t.tessControl, &program.stages.tessControl},
                                                           {t.tessEvaluation, &program.stages.tessEvaluation},
                                                           {t.fragment, &program.stages.fragment},
                                                           {t.compute, &program.stages.compute}};
    std::string error;
    for (const auto& [path, out] : stages)
        if (path && !assembler.stage(path, *out, error)) return Diagnostic::error(ErrorCode::Internal, error);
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

Result<std::string> assembleStageText(const std::string& text, NoiseLookup noise) {
    const MaterialGlsl none;
    std::map<int, SourceOrigin> origins;
    ProgramVariant variant;
    variant.noise = noise;
    Assembler assembler(none, variant, origins);
    std::string out, error;
    if (!assembler.unshipped(text, true, out, error)) return Diagnostic::error(ErrorCode::Internal, error);
    return out;
}

Result<std::string> assembleMaterialLibrary(const MaterialGlsl& material, NoiseLookup noise) {
    const std::optional<std::string> text = shaderFile("programs/material_library.glsl");
    if (!text) return Diagnostic::error(ErrorCode::Internal, "missing shader file shaders/programs/material_library.glsl");
    std::map<int, SourceOrigin> origins;
    ProgramVariant variant;
    variant.noise = noise;
    Assembler assembler(material, variant, origins);
    std::string out, error;
    if (!assembler.unshipped(*text, false, out, error)) return Diagnostic::error(ErrorCode::Internal, error);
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
