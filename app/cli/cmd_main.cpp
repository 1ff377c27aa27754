// relevo with no command: the main job. Until the editor and renderer land it validates and evaluates
// the default material, and says so.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"

namespace relevo::cli {

int runMain(const std::vector<std::string>& argv) {
    Args args(argv, {}, {});
    args.expectPositionals(0);
    const std::string path = defaultMaterialPath();
    std::cout << "relevo: the editor and renderer are not built yet; validating and evaluating the default\n"
                 "material instead: "
              << path << "\n";
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    auto evaluator = makeEvaluator(*preset, path);
    if (!evaluator) return kBadInput;
    std::cout << "valid: " << preset->graph.nodes.size() << " nodes, " << preset->graph.links.size() << " links\n"
              << "displacement on the unit sphere (x, y, z → h):\n";
    for (int i = 0; i < 8; ++i) {
        const double a = i * 0.785398, x = std::cos(a), y = std::sin(a);
        SurfacePoint p;
        p.position = {x * 0.8, y * 0.8, 0.6};
        p.normal = p.position;
        std::printf("  %+.3f %+.3f %+.3f → %+.6f\n", p.position[0], p.position[1], p.position[2],
                    evaluator->evaluate(p).displacement);
    }
    return kOk;
}

}  // namespace relevo::cli
