// relevo export PRESET -o DIR: the standalone shader set, material.glsl, the baked maps, the images,
// uniforms.json and README.md, for other engines (docs/EXPORT.md).
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/mesh_option.h"
#include "app/cli/preset_io.h"
#include "app/cli/render_options.h"
#include "app/export/export_targets.h"
#include "app/render/camera.h"
#include "app/render/material_export.h"
#include "core/glsl_generator.h"
#include "core/limits.h"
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
    flags.insert({"-o", "--size", "--bake-size", "--target", "--mesh", kPathFlag});
    auto switches = renderSwitches();
    switches.insert({"--force", "--line-directives"});
    Args args(argv, flags, switches);
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto dir = args.value("-o");
    if (!dir) throw UsageError{"missing -o DIR"};
    const auto targets = parseExportTargets(args.value("--target").value_or("gl"));
    if (!targets) throw UsageError{std::string("--target must be ") + kExportTargetNames};
    const std::array<int, 2> size = args.size("--size", 16, 8192).value_or(kDefaultExportSize);
    const int bakeSize = args.integer("--bake-size", 16, limits::kBakeSize).value_or(1024);
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    auto mesh = meshFrom(args, *preset, path);
    if (!mesh) {
        std::cerr << locatedMessage(mesh.error()) << "\n";
        return kBadInput;
    }
    RenderSettings settings = renderSettingsFrom(args, preset->graph.settings);
    // The maps are baked as relevo render bakes them, and the bounds, the framing and the height
    // range follow from them as there, so the export draws what relevo render draws.
    auto session = GpuSession::open(*preset, path, evaluationPathFrom(args));
    if (!session) {
        std::cerr << "relevo export: nothing written: the export bakes the height and normal maps on the GPU\n";
        return kBadInput;
    }
    Diagnostics diagnostics;
    auto baked = bakeForExport(*session->renderer, bakeSize, settings, diagnostics);
    printDiagnostics(diagnostics, path);  // a successful bake's warnings too
    if (!baked) return kBadInput;
    settings.heightRange = {baked->hmin, baked->hmax};
    applyDisplacementBounds(settings, session->renderer->displacementBounds(settings.surface, settings.shape));
    const OrbitCamera camera = cameraFrom(args, settings);
    ExportMesh exportMesh;
    if (*mesh) {  // the mesh program's values are relevo render --mesh's
        if (Status uploaded = session->renderer->setMesh(*mesh); !uploaded) {
            std::cerr << locatedMessage(uploaded.error()) << "\n";
            return kBadInput;
        }
        exportMesh = exportMeshOf(**mesh, settings, session->renderer->meshDisplacementBounds());
        if (args.value("--camera")) exportMesh.camera = cameraFrom(args, settings, true);
    }
    if (args.has("--force") && !replaceSymlinkedFolder(*dir)) return kBadInput;

    ExportInputs inputs;
    inputs.sourceName = std::filesystem::path(path).filename().string();
    inputs.baseDir = std::filesystem::absolute(path).parent_path().string();
    inputs.settings = settings;
    inputs.camera = camera;
    inputs.size = size;
    inputs.maxTessLevel = session->context->maxTessGenLevel();
    inputs.lineDirectives = args.has("--line-directives");
    inputs.maps = &*baked;
    inputs.writeMap = [](const std::string& p, const ImagePixels& pixels, int bits) { return writeImage(p, pixels, bits); };
    inputs.images = session->images.get();
    inputs.targets = exportTargetHook(*targets);
    inputs.mesh = exportMesh;
    if (Status exported = exportShaderSet(preset->graph, inputs, *dir); !exported) {
        // A file or folder it could not write is named by the message itself.
        std::cerr << (isWriteProblem(exported.error().code) ? "" : "relevo export: ") << locatedMessage(exported.error()) << "\n";
        return kBadInput;
    }
    std::cout << *dir << "\n";
    return kOk;
}

}  // namespace relevo::cli
