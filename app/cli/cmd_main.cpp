// relevo with no command: the main job. With a display it opens the editor on the default material;
// without one it renders the default material headless and prints the image's path.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"

namespace relevo::cli {

namespace {
bool haveDisplay() {
    const char* x = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wayland && *wayland);
}
}  // namespace

int runMain(const std::vector<std::string>& argv) {
    Args args(argv, {}, {});
    args.expectPositionals(0);
    const std::string preset = defaultMaterialPath();
    if (haveDisplay() && editorAvailable()) return runEdit({preset});
    const std::string out = (std::filesystem::temp_directory_path() / "relevo-default-material.png").string();
    std::cerr << "relevo: no display; rendering " << preset << " headless (tessellated | POM)\n";
    return runRender({preset, "-o", out, "--size", "1600x600"});
}

}  // namespace relevo::cli
