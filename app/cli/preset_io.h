// Loading presets for commands: diagnostics printed in one format, images loaded through OIIO.
#pragma once
#include <optional>
#include <string>

#include "core/bounds.h"
#include "core/eval.h"
#include "core/surface.h"
#include "core/preset.h"

namespace relevo::cli {

void printDiagnostics(const Diagnostics& diagnostics, const std::string& file);

// Loads and validates a preset, printing every diagnostic to stderr; nullopt when any is an error.
std::optional<Preset> loadValidPreset(const std::string& path);

// Builds the CPU evaluator (images relative to the preset's folder); prints diagnostics on failure.
std::optional<Evaluator> makeEvaluator(const Preset& preset, const std::string& presetPath);

// The guaranteed bounds of the preset's displacement over a surface (images relative to the
// preset's folder); an image that cannot be read is printed and its bounds are unbounded
// (bounds.diagnostics says so).
GraphBounds presetBounds(const Preset& preset, const std::string& presetPath, SurfaceKind surface,
                                        const SurfaceShape& shape);

// Where the shipped materials live: next to the executable's source tree, or RELEVO_MATERIALS_DIR.
std::string materialsDir();
std::string defaultMaterialPath();

}  // namespace relevo::cli
