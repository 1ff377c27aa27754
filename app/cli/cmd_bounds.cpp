// relevo bounds PRESET [--surface S]: guaranteed bounds of the displacement over a whole surface, by
// interval analysis of the graph (core/bounds.h).
#include <iomanip>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"
#include "core/bounds.h"
#include "core/surface.h"

namespace relevo::cli {

int runBounds(const std::vector<std::string>& argv) {
    Args args(argv, {"--surface"}, {});
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    SurfaceKind surface = preset->graph.settings.surface;
    parseSurface(args.choice("--surface", surfaceNames(), std::string(surfaceName(surface))), surface);

    const GraphBounds bounds = presetBounds(*preset, path, surface, SurfaceShape{});
    if (!bounds.diagnostics.empty()) return kBadInput;
    std::cout << "surface " << surfaceName(surface) << "\n"
              << std::setprecision(6) << "frequency " << bounds.maxFrequency << " cycles per object unit\n"
              << "rate " << bounds.rate << " per object unit\n"
              << "height scale " << preset->graph.settings.heightScale << "\n"
              << std::setprecision(17) << bounds.height.lo << " " << bounds.height.hi << "\n";
    return kOk;
}

}  // namespace relevo::cli
