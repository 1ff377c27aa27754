// The format readers behind app/mesh/mesh_loader.h. Each returns positions, uvs and indices in the
// file's own units, normals and tangents complete (the file's, or computed as the format expects),
// every value finite; the loader then checks, fits and adds the displacement directions.
#pragma once
#include <string>
#include <string_view>

#include "app/mesh/mesh_loader.h"

namespace relevo::mesh_detail {

Result<TriangleMesh> readObj(std::string_view bytes, const std::string& name);
Result<TriangleMesh> readGltf(std::string_view bytes, const std::string& name, bool binary, const MeshLoadOptions& options);

}  // namespace relevo::mesh_detail
