// relevo bake PRESET -o height.png [--normal normal.png] [--size N]: 16-bit maps baked on the GPU.
#include <cstdio>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/preset_io.h"
#include "app/cli/render_options.h"

namespace relevo::cli {

int runBake(const std::vector<std::string>& argv) {
    auto flags = renderValueFlags();
    flags.insert({"-o", "--normal", "--size"});
    Args args(argv, flags, renderSwitches());
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto out = args.value("-o");
    if (!out) throw UsageError{"missing -o height.png"};
    const int size = args.integer("--size", 1, 8192).value_or(1024);
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    const RenderSettings settings = renderSettingsFrom(args, preset->graph.settings);
    auto session = GpuSession::open(*preset, path);
    if (!session) return kBadInput;
    Diagnostics diagnostics;
    auto maps = session->renderer->bake(size, settings, diagnostics);
    if (!maps) {
        printDiagnostics(diagnostics, path);
        return kBadInput;
    }
    std::string error;
    if (!writeImage(*out, maps->heightPixels(), 16, error)) {
        std::cerr << error << "\n";
        return kBadInput;
    }
    std::cout << *out << "\n";
    if (const auto normal = args.value("--normal")) {
        if (!writeImage(*normal, maps->normalPixels(), 16, error)) {
            std::cerr << error << "\n";
            return kBadInput;
        }
        std::cout << *normal << "\n";
    }
    // The height map stores (h − hmin) / (hmax − hmin); the range is needed to undo that.
    std::printf("height range: %.9g %.9g\n", maps->hmin, maps->hmax);
    return kOk;
}

}  // namespace relevo::cli
