// relevo edit [PRESET]: the editor window, optionally scripted and saved as a screenshot (for tests).
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"
#include "app/editor/editor.h"

namespace relevo::cli {

bool editorAvailable() { return true; }

int runEdit(const std::vector<std::string>& argv) {
    Args args(argv, {"--screenshot", "--frames", "--script", "--save-to"}, {});
    args.expectPositionals(1);
    editor::EditorOptions options;
    options.presetPath = args.positionals().empty() ? defaultMaterialPath() : args.positional(0, "PRESET");
    options.screenshotPath = args.value("--screenshot").value_or("");
    options.frames = args.integer("--frames", 1, 100000).value_or(3);
    options.saveTo = args.value("--save-to").value_or("");
    options.materialsDir = std::filesystem::path(defaultMaterialPath()).parent_path().string();
    if (args.has("--frames") && options.screenshotPath.empty() && !args.has("--script"))
        throw UsageError{"--frames needs --screenshot"};
    if (auto script = args.value("--script")) {
        Result<editor::Script> loaded = editor::loadScript(*script);
        if (!loaded) {
            std::cerr << formatDiagnostic(loaded.error()) << "\n";
            return kBadInput;
        }
        options.script = std::move(*loaded);
    }
    return editor::runEditor(options);
}

}  // namespace relevo::cli
