// Preset loading and diagnostics printing shared by the commands.
#include "app/cli/preset_io.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/image/oiio_image_loader.h"
#include "core/validate.h"

namespace relevo::cli {

void printDiagnostics(const Diagnostics& diagnostics, const std::string& file) {
    for (Diagnostic d : diagnostics) {
        if (d.file.empty()) d.file = file;
        std::cerr << formatDiagnostic(d) << "\n";
    }
}

std::optional<Preset> loadValidPreset(const std::string& path) {
    PresetLoad load = loadPresetFile(path);
    printDiagnostics(load.diagnostics, path);
    if (!load.preset) return std::nullopt;
    const ValidatedGraph validated = validate(load.preset->graph);
    printDiagnostics(validated.diagnostics, path);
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
    // Validation problems were printed by loadValidPreset already; print the rest (images).
    Diagnostics rest;
    for (const Diagnostic& d : diagnostics)
        if (d.pointer.empty()) rest.push_back(d);
    printDiagnostics(rest, presetPath);
    return evaluator;
}

std::string materialsDir() {
    if (const char* dir = std::getenv("RELEVO_MATERIALS_DIR"); dir && *dir) return dir;
    return RELEVO_MATERIALS_DIR;
}

std::string defaultMaterialPath() { return materialsDir() + "/marble.json"; }

}  // namespace relevo::cli
