// A headless GL context plus a material renderer for one preset: what every GPU command starts with.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "app/gl/headless_context.h"
#include "app/image/oiio_image_loader.h"
#include "app/render/material_renderer.h"
#include "app/cli/args.h"
#include "core/preset.h"

namespace relevo::cli {

// The value flag of the commands that choose how the graph is evaluated on the GPU.
inline constexpr const char* kPathFlag = "--path";
// --path specialised|interpreted (default specialised).
EvaluationPath evaluationPathFrom(const Args& args);

struct GpuSession {
    std::unique_ptr<gl::HeadlessContext> context;
    std::unique_ptr<OiioImageLoader> images;
    std::unique_ptr<MaterialRenderer> renderer;

    // Creates the context and loads the graph; prints diagnostics (with the preset's path) on failure.
    // The renderer draws, bakes and evaluates through `path`.
    // fromFile false: the graph was made by the command (render --height-map), so diagnostics lose
    // their JSON pointers, which would point into a file that does not hold it.
    static std::optional<GpuSession> open(const Preset& preset, const std::string& presetPath,
                                          EvaluationPath path = EvaluationPath::Specialised, bool fromFile = true);
};

}  // namespace relevo::cli
