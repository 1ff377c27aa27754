// relevo export PRESET -o DIR: the standalone shader set and a JSON list of its uniforms, for other engines.
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"
#include "app/cli/render_options.h"
#include "app/export/export_targets.h"
#include "app/render/camera.h"
#include "app/render/material_export.h"
#include "core/glsl_generator.h"
#include "core/render_settings.h"

namespace relevo::cli {

namespace {

// --force on a DIR that is a symbolic link: the link goes (its target is untouched) and the export
// takes its place. Without --force exportShaderSet refuses the link.
bool replaceSymlinkedFolder(const std::string& dir) {
    std::string link = dir;
    while (link.size() > 1 && link.back() == '/') link.pop_back();
    std::error_code ec;
    if (!std::filesystem::is_symlink(link, ec)) return true;
    if (std::filesystem::remove(link, ec)) return true;
    std::cerr << "cannot export to '" << dir << "': cannot remove the symbolic link: " << ec.message() << "\n";
    return false;
}

}  // namespace

int runExport(const std::vector<std::string>& argv) {
    auto flags = renderValueFlags();
    flags.insert("-o");
    flags.insert("--target");
    auto switches = renderSwitches();
    switches.insert("--force");
    Args args(argv, flags, switches);
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto dir = args.value("-o");
    if (!dir) throw UsageError{"missing -o DIR"};
    const auto targets = parseExportTargets(args.value("--target").value_or("gl"));
    if (!targets) throw UsageError{std::string("--target must be ") + kExportTargetNames};
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    RenderSettings settings = renderSettingsFrom(args, preset->graph.settings);
    // The bounds size and cull patches and frame the camera, as relevo render draws. An image that
    // cannot be read leaves them unbounded (no culling): the export itself reads no image.
    const GraphBounds bounds = presetBounds(*preset, path, settings.surface, settings.shape);
    if (!bounds.diagnostics.empty()) std::cerr << "relevo export: warning: no height bounds, patch culling off in uniforms.json\n";
    applyDisplacementBounds(settings, displacementBoundsOf(bounds));
    // Every uniform with the value Relevo draws with; matrices for the default framed camera.
    const OrbitCamera camera = cameraFrom(args, settings);
    if (args.has("--force") && !replaceSymlinkedFolder(*dir)) return kBadInput;
    if (Status exported = exportShaderSet(preset->graph, std::filesystem::path(path).filename().string(), settings, camera, *dir,
                                            exportTargetHook(*targets));
        !exported) {
        // A file or folder it could not write is named by the message itself.
        std::cerr << (isWriteProblem(exported.error().code) ? "" : "relevo export: ") << locatedMessage(exported.error()) << "\n";
        return kBadInput;
    }
    std::cout << *dir << "\n";
    return kOk;
}

}  // namespace relevo::cli
