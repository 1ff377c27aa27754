// libFuzzer target: preset text → parsePreset → validate → generateMaterial → assembleProgram for every
// ProgramKind and the interpreter's lowering → glslang (the reference GLSL front end: compile every
// stage, link; not in relevo_fuzz_codegen, built with RELEVO_FUZZ_NO_GLSLANG), plus the invariants
// the editor relies on (canonical save round-trips, CPU evaluation is finite-safe). A valid graph
// whose generated GLSL glslang rejects is a generator bug. Parameters are uniforms, so most mutated
// inputs generate a source seen before; each distinct program goes through glslang once.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <memory>
#include <optional>
#include <unordered_set>
#include <vector>

#ifndef RELEVO_FUZZ_NO_GLSLANG
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#endif

#include "core/eval.h"
#include "core/glsl_generator.h"
#include "core/graph_program.h"
#include "core/preset.h"
#include "core/validate.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
    std::fprintf(stderr, "relevo_fuzz_preset: invariant broken: %s %s\n", what, detail.c_str());
    std::abort();
}

#ifndef RELEVO_FUZZ_NO_GLSLANG
// Compiles and links the program's stages as OpenGL 4.50 core; the info logs on failure.
std::optional<std::string> glslangRejects(const relevo::StageSources& s) {
    static const bool initialised = glslang::InitializeProcess();
    (void)initialised;
    const std::pair<EShLanguage, const std::string*> stages[] = {
        {EShLangVertex, &s.vertex}, {EShLangTessControl, &s.tessControl}, {EShLangTessEvaluation, &s.tessEvaluation},
        {EShLangFragment, &s.fragment}, {EShLangCompute, &s.compute}};
    std::vector<std::unique_ptr<glslang::TShader>> shaders;
    glslang::TProgram program;
    for (const auto& [language, text] : stages) {
        if (text->empty()) continue;
        auto shader = std::make_unique<glslang::TShader>(language);
        const char* source = text->c_str();
        shader->setStrings(&source, 1);
        if (!shader->parse(GetDefaultResources(), 450, ECoreProfile, false, false, EShMsgDefault))
            return std::string(shader->getInfoLog());
        program.addShader(shader.get());
        shaders.push_back(std::move(shader));
    }
    if (!program.link(EShMsgDefault)) return std::string(program.getInfoLog());
    return std::nullopt;
}

std::uint64_t fnv1a(const relevo::StageSources& s) {
    std::uint64_t h = 14695981039346656037ull;
    for (const std::string* t : {&s.vertex, &s.tessControl, &s.tessEvaluation, &s.fragment, &s.compute}) {
        for (char c : *t) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        h = (h ^ 0xffu) * 1099511628211ull;  // stage separator
    }
    return h;
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace relevo;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    PresetLoad load = parsePreset(text, "fuzz.json");
    if (!load.preset) {
        if (!hasErrors(load.diagnostics)) fail("a refused preset has no error diagnostic");
        return 0;
    }
    // Load → save → load gives the same preset, and saving is canonical (same bytes twice).
    const std::string saved = serializePreset(*load.preset);
    PresetLoad again = parsePreset(saved, "fuzz-saved.json");
    if (!again.preset) fail("the saved form of a loaded preset does not load", saved);
    if (!(*again.preset == *load.preset)) fail("load → save → load changed the preset", saved);
    if (serializePreset(*again.preset) != saved) fail("saving is not canonical", saved);

    const Graph& graph = load.preset->graph;
    const ValidatedGraph validated = validate(graph);
    if (!validated.ok) return 0;
    const MaterialGlsl material = generateMaterial(graph, validated);
    for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake, ProgramKind::Eval, ProgramKind::Mesh}) {
        const auto program = assembleProgram(kind, material, TessSpacing::FractionalOdd);
        if (!program) fail("assembleProgram failed", program.error().message);
#ifndef RELEVO_FUZZ_NO_GLSLANG
        static std::unordered_set<std::uint64_t> checked;
        if (checked.insert(fnv1a(program->stages)).second)
            if (auto log = glslangRejects(program->stages)) fail("glslang rejects the generated GLSL", *log);
#endif
    }
    // The interpreter's lowering: a graph it cannot run says why; one it can run has a program
    // whose material assembles.
    if (auto lowered = lowerGraph(graph, validated, {})) {
        if (const auto program = assembleProgram(ProgramKind::Tessellated, interpreterMaterial(*lowered), TessSpacing::FractionalOdd); !program)
            fail("the interpreter's program does not assemble", program.error().message);
    } else if (lowered.error().message.empty()) {
        fail("a graph the interpreter refuses has no reason");
    }
    // The CPU evaluator (without images) at a few points.
    Diagnostics diagnostics;
    if (auto evaluator = Evaluator::create(graph, diagnostics)) {
        for (double x : {0.0, 0.7, -3.5}) {
            SurfacePoint p;
            p.position = {x, 0.5, 0.25};
            p.normal = {0.0, 0.0, 1.0};
            p.uv = {0.25, x};
            (void)evaluator->evaluate(p);
        }
    }
    return 0;
}
