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

// The two halves of shaderFile(), for callers that keep work derived from the embedded texts:
// the file from RELEVO_SHADER_DIR (nothing when the variable is unset or the folder lacks it), and
// the embedded text itself, which lives as long as the program.
std::optional<std::string> shaderFileOverride(std::string_view path);
std::optional<std::string_view> embeddedShaderFile(std::string_view path);
// Whether RELEVO_SHADER_DIR is set, i.e. whether shaderFileOverride can find anything (a caller
// reading many files asks once instead of reading the environment for each).
bool shaderOverridesEnabled();

// Every embedded path, sorted.
std::vector<std::string> shaderFilePaths();

}  // namespace relevo
