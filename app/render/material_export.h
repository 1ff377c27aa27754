// What `relevo export` and `relevo bake` write, as functions the editor's File > Export menu calls too,
// so the command line and the editor produce identical files.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "app/render/camera.h"
#include "app/render/material_renderer.h"
#include "core/preset.h"
#include "core/render_settings.h"

namespace relevo {

// The standalone shader set (tessellated/pom/bake stages) and uniforms.json into dir (created).
// sourceName is the preset's file name recorded in uniforms.json. camera gives the "frame" matrices.
// False with error on failure; *writeFailed tells a file-writing failure (error names the file) from a
// code-generation one. The graph must be valid.
bool exportShaderSet(const Graph& graph, const std::string& sourceName, const RenderSettings& settings,
                     const OrbitCamera& camera, const std::string& dir, std::string& error, bool* writeFailed = nullptr);

// The camera relevo export/render use without --camera: framing the surface with its relief's
// guaranteed bounds (settings.heightBounds).
OrbitCamera defaultExportCamera(const RenderSettings& settings);

// Writes one image file (the image library's writeImage at 16 bits, supplied by the caller so this
// library needs no image library).
using ImageWriter = std::function<bool(const std::string& path, const ImagePixels& pixels, std::string& error)>;

// relevo bake: bakes at size² and writes the 16-bit height map (and the normal map when normalPath is
// set). The renderer must hold the graph (setGraph). Returns the maps, or nullopt with diagnostics/error.
std::optional<BakedMaps> exportBakedMaps(MaterialRenderer& renderer, int size, const RenderSettings& settings,
                                         const std::string& heightPath, const std::string& normalPath,
                                         const ImageWriter& write, Diagnostics& diagnostics, std::string& error);

}  // namespace relevo
