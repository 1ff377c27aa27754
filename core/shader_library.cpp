// Looks up embedded shader files, with an optional on-disk override for live editing.
#include "core/shader_library.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/shader_library_table.h"

namespace relevo {

namespace {
const char* overrideDir() {
    const char* dir = std::getenv("RELEVO_SHADER_DIR");
    return dir && *dir ? dir : nullptr;
}
}  // namespace

bool shaderOverridesEnabled() { return overrideDir() != nullptr; }

std::optional<std::string> shaderFileOverride(std::string_view path) {
    if (const char* dir = overrideDir()) {
        std::ifstream in(std::string(dir) + "/" + std::string(path), std::ios::binary);
        if (in) {
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }
    }
    return std::nullopt;
}

std::optional<std::string_view> embeddedShaderFile(std::string_view path) {
    for (const embedded::EmbeddedFile* f = embedded::files; f->path; ++f)
        if (path == f->path) return std::string_view(f->data, f->size);
    return std::nullopt;
}

std::optional<std::string> shaderFile(std::string_view path) {
    if (std::optional<std::string> text = shaderFileOverride(path)) return text;
    if (std::optional<std::string_view> text = embeddedShaderFile(path)) return std::string(*text);
    return std::nullopt;
}

std::vector<std::string> shaderFilePaths() {
    std::vector<std::string> paths;
    for (const embedded::EmbeddedFile* f = embedded::files; f->path; ++f) paths.emplace_back(f->path);
    std::sort(paths.begin(), paths.end());
    return paths;
}

}  // namespace relevo
