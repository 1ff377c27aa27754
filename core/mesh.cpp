#include "core/mesh.h"

#include <algorithm>
#include <cctype>

#include "core/limits.h"

namespace relevo {

bool isMeshPath(std::string_view path) {
    const std::size_t dot = path.rfind('.');
    if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return false;
    std::string extension(path.substr(dot + 1));
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return extension == "obj" || extension == "gltf" || extension == "glb";
}

bool isMeshSettingValue(std::string_view path) {
    const bool printable = std::all_of(path.begin(), path.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x20 && c != 0x7f; });
    return !path.empty() && path.size() <= limits::kStringBytes && printable && isMeshPath(path);
}

}  // namespace relevo
