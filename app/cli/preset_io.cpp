// Preset loading and diagnostics printing shared by the commands.
#include "app/cli/preset_io.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "app/image/oiio_image_loader.h"
#include "core/validate.h"

namespace relevo::cli {
namespace {
constexpr std::size_t kMaxPrintedDiagnostics = 100;  // per list printed; docs/LIMITS.md
}  // namespace

void printDiagnostics(const Diagnostics& diagnostics, const std::string& file) {
    // At most kMaxPrintedDiagnostics lines (a hostile preset can make hundreds of thousands), then one
    // line for the rest. When some must be left out, errors go first so none is hidden behind warnings;
    // exit codes come from the diagnostics themselves, never from what was printed.
    std::vector<const Diagnostic*> shown;
    shown.reserve(diagnostics.size());
    for (const Diagnostic& d : diagnostics) shown.push_back(&d);
    if (shown.size() > kMaxPrintedDiagnostics)
        std::stable_partition(shown.begin(), shown.end(), [](const Diagnostic* d) { return d->severity == Severity::Error; });
    std::size_t leftErrors = 0, leftWarnings = 0;
    for (std::size_t i = 0; i < shown.size(); ++i) {
        if (i >= kMaxPrintedDiagnostics) {
            ++(shown[i]->severity == Severity::Error ? leftErrors : leftWarnings);
            continue;
        }
        Diagnostic d = *shown[i];
        if (d.file.empty()) d.file = file;
        std::cerr << formatDiagnostic(d) << "\n";
    }
    if (leftErrors + leftWarnings > 0)
        std::cerr << escapeControlCharacters(file) << ": … and " << leftErrors + leftWarnings << " more (" << leftErrors
                  << (leftErrors == 1 ? " error, " : " errors, ") << leftWarnings << (leftWarnings == 1 ? " warning)" : " warnings)")
                  << "\n";
}

std::optional<Preset> loadValidPreset(const std::string& path) {
    PresetLoad load = loadPresetFile(path);
    if (!load.preset) {
        printDiagnostics(load.diagnostics, path);
        return std::nullopt;
    }
    // The loader's warnings and validation's diagnostics in one list, so one limit covers both.
    ValidatedGraph validated = validate(load.preset->graph);
    Diagnostics all = std::move(load.diagnostics);
    all.insert(all.end(), validated.diagnostics.begin(), validated.diagnostics.end());
    printDiagnostics(all, path);
    if (!validated.ok) return std::nullopt;
    return std::move(load.preset);
}

GraphBounds presetBounds(const Preset& preset, const std::string& presetPath, SurfaceKind surface,
                                        const SurfaceShape& shape) {
    OiioImageLoader images;
    const std::string folder = std::filesystem::path(presetPath).parent_path().string();
    GraphBounds bounds = graphBounds(preset.graph, validate(preset.graph), surfaceDomain(surface, shape), &images, folder);
    printDiagnostics(bounds.diagnostics, presetPath);
    return bounds;
}

std::optional<Evaluator> makeEvaluator(const Preset& preset, const std::string& presetPath) {
    OiioImageLoader images;
    Diagnostics diagnostics;
    const std::string folder = std::filesystem::path(presetPath).parent_path().string();
    auto evaluator = Evaluator::create(preset.graph, diagnostics, &images, folder);
    // Validation's diagnostics come first and loadValidPreset printed them already; print the rest
    // (images, located at /nodes/N/params/path like validation's, so told apart by position).
    const std::size_t validation = std::min(validate(preset.graph).diagnostics.size(), diagnostics.size());
    printDiagnostics(Diagnostics(diagnostics.begin() + static_cast<long>(validation), diagnostics.end()), presetPath);
    return evaluator;
}

std::string materialsDir() {
    if (const char* dir = std::getenv("RELEVO_MATERIALS_DIR"); dir && *dir) return dir;
    return RELEVO_MATERIALS_DIR;
}

std::string defaultMaterialPath() { return materialsDir() + "/marble.json"; }

}  // namespace relevo::cli
