// libFuzzer target: preset text → parsePreset → validate → generateMaterial → assembleProgram for every
// ProgramKind, plus the invariants the editor relies on (canonical save round-trips, CPU evaluation is
// finite-safe). glslang is not linked (Debian packages no glslang library we use); generated programs
// are checked by glslangValidator in relevo_glsl_validator_tests instead.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/eval.h"
#include "core/glsl_generator.h"
#include "core/preset.h"
#include "core/validate.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
    std::fprintf(stderr, "relevo_fuzz_preset: invariant broken: %s %s\n", what, detail.c_str());
    std::abort();
}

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
    for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake, ProgramKind::Eval}) {
        std::string error;
        if (!assembleProgram(kind, material, TessSpacing::FractionalOdd, error)) fail("assembleProgram failed", error);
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
