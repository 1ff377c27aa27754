// A headless GL context plus a material renderer for one preset: what every GPU command starts with.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "app/gl/headless_context.h"
#include "app/image/oiio_image_loader.h"
#include "app/render/material_renderer.h"
#include "core/preset.h"

namespace relevo::cli {

struct GpuSession {
    std::unique_ptr<gl::HeadlessContext> context;
    std::unique_ptr<OiioImageLoader> images;
    std::unique_ptr<MaterialRenderer> renderer;

    // Creates the context and loads the graph; prints diagnostics (with the preset's path) on failure.
    static std::optional<GpuSession> open(const Preset& preset, const std::string& presetPath);
};

}  // namespace relevo::cli
