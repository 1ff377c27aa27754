#include "app/cli/mesh_option.h"

#include <filesystem>

#include "app/mesh/mesh_loader.h"

namespace relevo::cli {

Result<std::shared_ptr<const TriangleMesh>> meshFrom(const Args& args, const Preset& preset, const std::string& presetPath) {
    std::string path;
    if (auto flag = args.value("--mesh")) path = *flag;
    else if (!preset.graph.settings.mesh.empty())
        path = (std::filesystem::path(presetPath).parent_path() / preset.graph.settings.mesh).lexically_normal().string();
    if (path.empty()) return std::shared_ptr<const TriangleMesh>();
    Result<TriangleMesh> mesh = loadMesh(path);
    if (!mesh) return std::move(mesh).error();
    return std::make_shared<const TriangleMesh>(std::move(*mesh));
}

}  // namespace relevo::cli
