// The mesh `relevo render` draws instead of the surface: --mesh FILE, else the preset's "mesh" setting.
#pragma once
#include <memory>
#include <string>

#include "app/cli/args.h"
#include "core/mesh.h"
#include "core/preset.h"
#include "core/result.h"

namespace relevo::cli {

// --mesh FILE (relative to the working folder), else the preset's "mesh" setting (relative to the
// preset's folder), loaded, completed and fitted (app/mesh/mesh_loader.h); null when neither is
// given. The loader's error names the file and the line or JSON pointer.
Result<std::shared_ptr<const TriangleMesh>> meshFrom(const Args& args, const Preset& preset, const std::string& presetPath);

}  // namespace relevo::cli
