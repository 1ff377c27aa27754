// relevo validate PRESET: prints every diagnostic; exit 1 if any is an error.
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"

namespace relevo::cli {

int runValidate(const std::vector<std::string>& argv) {
    Args args(argv, {}, {});
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    std::cout << path << ": ok (" << preset->graph.nodes.size() << " nodes, " << preset->graph.links.size() << " links)\n";
    return kOk;
}

}  // namespace relevo::cli
