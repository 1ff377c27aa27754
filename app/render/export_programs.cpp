// The OpenGL-layout shader files of an export and the further targets' files.
#include "app/render/export_programs.h"

#include "core/render_settings.h"

namespace relevo {

bool isExportTargetFolder(const std::string& name) { return name == "vulkan" || name == "hlsl" || name == "msl"; }

bool isExportTargetFile(const std::string& path) {
    const std::size_t slash = path.find('/');
    if (slash == std::string::npos || !isExportTargetFolder(path.substr(0, slash))) return false;
    const std::string name = path.substr(slash + 1);
    if (name.empty() || name[0] == '.' || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789._-") != std::string::npos) return false;
    for (std::string_view ending : {".spv", ".vert", ".tesc", ".tese", ".frag", ".hlsl", ".metal", ".json"})
        if (name.size() > ending.size() && name.compare(name.size() - ending.size(), ending.size(), ending) == 0) return true;
    return false;
}

std::map<std::string, int> exportSamplerUnits(const MaterialGlsl& material) {
    std::map<std::string, int> units{{"u_heightTexture", kHeightTextureUnit}, {"u_normalMap", kNormalMapUnit},
                                     {"u_environmentMap", kEnvironmentMapUnit}};
    for (const SamplerBinding& s : material.samplers) units[s.name] = kFirstImageUnit + s.unit;
    return units;
}

}  // namespace relevo
