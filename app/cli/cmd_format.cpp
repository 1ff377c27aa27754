// relevo format PRESET [-o OUT]: rewrites a preset in Relevo's canonical form (what the editor saves).
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"
#include "core/atomic_file.h"
#include "core/preset.h"

namespace relevo::cli {

int runFormat(const std::vector<std::string>& argv) {
    Args args(argv, {"-o"}, {"--force"});
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const std::string out = args.value("-o").value_or(path);
    PresetLoad load = loadPresetFile(path);
    printDiagnostics(load.diagnostics, path);
    if (!load.preset) return kBadInput;
    // savePresetFile's writer, with --force passed on.
    if (Status saved = writeFileAtomically(out, serializePreset(*load.preset), {}, {.force = args.has("--force")}); !saved) {
        std::cerr << locatedMessage(saved.error()) << "\n";
        return kBadInput;
    }
    std::cout << out << "\n";
    return kOk;
}

}  // namespace relevo::cli
