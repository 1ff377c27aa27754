// What `relevo export` and `relevo bake` write, as functions the editor's File > Export menu calls too,
// so the command line and the editor produce identical files.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "app/render/camera.h"
#include "app/render/export_programs.h"
#include "app/render/material_renderer.h"
#include "core/preset.h"
#include "core/render_settings.h"

namespace relevo {

// The standalone shader set (tessellated/pom/bake stages) and uniforms.json into dir (created).
// sourceName is the preset's file name recorded in uniforms.json. camera gives the "frame" matrices.
// The graph must be valid. A file-writing failure (isWriteProblem: FileIo, WriteRefused; the message
// names the file or folder) is told from a code-generation one by its code. The stages get explicit
// OpenGL layouts; targets adds the files of further targets (app/export/export_targets.h).
Status exportShaderSet(const Graph& graph, const std::string& sourceName, const RenderSettings& settings, const OrbitCamera& camera,
                       const std::string& dir, const ExportTargetHook& targets = {});

// The codes of a failure to write a file or folder, whose message names it.
inline bool isWriteProblem(ErrorCode code) { return code == ErrorCode::FileIo || code == ErrorCode::WriteRefused; }

// The camera relevo export/render use without --camera: framing the surface with its relief's
// guaranteed bounds (settings.heightBounds); with mesh, a mesh fitted to the unit sphere instead.
OrbitCamera defaultExportCamera(const RenderSettings& settings, bool mesh = false);

// Writes one image file (the image library's writeImage at 16 bits, supplied by the caller so this
// library needs no image library).
using ImageWriter = std::function<Status(const std::string& path, const ImagePixels& pixels)>;

// relevo bake: bakes at size² and writes the 16-bit height map (and the normal map when normalPath is
// set). The renderer must hold the graph (setGraph). Returns the maps; or, when the bake fails, an
// error with the bake's code (its diagnostics are in diagnostics), or the writer's error.
Result<BakedMaps> exportBakedMaps(MaterialRenderer& renderer, int size, const RenderSettings& settings, const std::string& heightPath,
                                  const std::string& normalPath, const ImageWriter& write, Diagnostics& diagnostics);

}  // namespace relevo
