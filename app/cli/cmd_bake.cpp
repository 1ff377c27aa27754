// relevo bake PRESET -o height.png [--normal normal.png] [--size N]: 16-bit maps baked on the GPU.
#include <cstdio>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/preset_io.h"
#include "app/cli/render_options.h"
#include "app/render/material_export.h"
#include "core/atomic_file.h"
#include "core/limits.h"

namespace relevo::cli {

int runBake(const std::vector<std::string>& argv) {
    auto flags = renderValueFlags();
    flags.insert({"-o", "--normal", "--size", kPathFlag});
    auto switches = renderSwitches();
    switches.insert("--force");
    Args args(argv, flags, switches);
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto out = args.value("-o");
    if (!out) throw UsageError{"missing -o height.png"};
    const int size = args.integer("--size", 1, limits::kBakeSize).value_or(1024);
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    const RenderSettings settings = renderSettingsFrom(args, preset->graph.settings);
    auto session = GpuSession::open(*preset, path, evaluationPathFrom(args));
    if (!session) return kBadInput;
    Diagnostics diagnostics;
    const std::string normal = args.value("--normal").value_or("");
    const AtomicWriteOptions writeOptions{.force = args.has("--force")};
    for (const std::string& target : {*out, normal})
        if (Status refusal = target.empty() ? Status() : replaceRefusal(target, writeOptions); !refusal) {
            std::cerr << locatedMessage(refusal.error()) << "\n";  // before the bake, and before the height map is written
            return kBadInput;
        }
    auto maps = exportBakedMaps(*session->renderer, size, settings, *out, normal,
                                [&](const std::string& p, const ImagePixels& pixels) { return writeImage(p, pixels, 16, writeOptions); },
                                diagnostics);
    printDiagnostics(diagnostics, path);  // a successful bake's warnings too (non-finite texels repaired)
    if (!maps) {
        if (!hasErrors(diagnostics)) std::cerr << locatedMessage(maps.error()) << "\n";
        return kBadInput;
    }
    std::cout << *out << "\n";
    if (!normal.empty()) std::cout << normal << "\n";
    // The height map stores (h − hmin) / (hmax − hmin); the range is needed to undo that.
    std::printf("height range: %.9g %.9g\n", maps->hmin, maps->hmax);
    return kOk;
}

}  // namespace relevo::cli
