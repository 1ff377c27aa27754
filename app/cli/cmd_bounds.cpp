// relevo bounds PRESET [--surface S]: guaranteed bounds of the displacement over a whole surface, by
// interval analysis of the graph (core/bounds.h).
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"
#include "app/image/oiio_image_loader.h"
#include "core/bounds.h"
#include "core/surface.h"
#include "core/validate.h"

namespace relevo::cli {

int runBounds(const std::vector<std::string>& argv) {
    Args args(argv, {"--surface"}, {});
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    SurfaceKind surface = preset->graph.settings.surface;
    parseSurface(args.choice("--surface", {"sphere", "cylinder", "torus", "plane"}, std::string(surfaceName(surface))), surface);

    // Images relative to the preset's folder, as the evaluator reads them.
    OiioImageLoader images;
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const GraphBounds bounds =
        graphBounds(preset->graph, validate(preset->graph), surfaceDomain(surface, SurfaceShape{}), &images, folder);
    if (!bounds.diagnostics.empty()) {
        printDiagnostics(bounds.diagnostics, path);
        return kBadInput;
    }
    std::cout << "surface " << surfaceName(surface) << "\n"
              << std::setprecision(6) << "frequency " << bounds.maxFrequency << " cycles per object unit\n"
              << "rate " << bounds.rate << " per object unit\n"
              << "height scale " << preset->graph.settings.heightScale << "\n"
              << std::setprecision(17) << bounds.height.lo << " " << bounds.height.hi << "\n";
    return kOk;
}

}  // namespace relevo::cli
