// Command-line options that adjust how a material is drawn, shared by render, bake and export.
#pragma once
#include <set>
#include <string>

#include "app/cli/args.h"
#include "app/render/camera.h"
#include "core/render_settings.h"

namespace relevo::cli {

// The value flags and switches these options add to a command's own.
std::set<std::string> renderValueFlags();
std::set<std::string> renderSwitches();
extern const char* kRenderOptionsHelp;

// The preset's settings overridden by --surface, --tess, --pixels-per-edge, --patches, --pom-tess, --spacing, --height-scale,
// --pom-samples, --soft-shadows, --pom-source, --normals, --light, --shading.
RenderSettings renderSettingsFrom(const Args& args, const MaterialSettings& material);

// --camera az,el,dist, or a camera that frames the surface (or, with mesh, a mesh fitted to the
// unit sphere) with its relief at the default angle.
OrbitCamera cameraFrom(const Args& args, const RenderSettings& settings, bool mesh = false);

}  // namespace relevo::cli
