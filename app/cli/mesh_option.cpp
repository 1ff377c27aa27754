#include "app/cli/mesh_option.h"

#include <filesystem>

#include "app/mesh/mesh_loader.h"

namespace relevo::cli {

Result<std::shared_ptr<const TriangleMesh>> meshFrom(const Args& args, const Preset& preset, const std::string& presetPath) {
    if (auto flag = args.value("--mesh")) return loadMeshShared(*flag);
    return loadMeshShared(preset.graph.settings.mesh, std::filesystem::path(presetPath).parent_path().string());
}

}  // namespace relevo::cli
