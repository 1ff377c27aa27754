// Looks up shader files (GLSL lives in shaders/, embedded into the binary at build time).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace relevo {

// Returns the text of shaders/<path>. When the environment variable RELEVO_SHADER_DIR names a
// folder, files are read from there first, so shaders can be edited without rebuilding.
std::optional<std::string> shaderFile(std::string_view path);

// Every embedded path, sorted.
std::vector<std::string> shaderFilePaths();

}  // namespace relevo
