// Loading a user's mesh: OBJ (tinyobjloader) and glTF 2.0 (.gltf, .glb; tinygltf) into a TriangleMesh
// (core/mesh.h) that is checked, completed (normals, tangents, displacement directions) and fitted to
// the unit sphere (core/mesh_geometry.h). Every refusal names the file and the place: the line of an
// OBJ, the JSON pointer of a glTF. Limits: core/limits.h (docs/LIMITS.md, "Meshes").
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/mesh.h"
#include "core/mesh_geometry.h"
#include "core/result.h"

namespace relevo {

enum class MeshFormat { Obj, Gltf, Glb };

// The format a path's extension names (.obj, .gltf, .glb, any case), or nothing.
std::optional<MeshFormat> meshFormatOfPath(const std::string& path);

struct MeshLoadOptions {
    // The folder a .gltf's external buffers (uri "mesh.bin") are read from, relative to it only
    // (no absolute path, no ".." leaving it, no URL). Empty: external buffers are refused, only
    // embedded (data: URIs, the .glb's BIN chunk) are read.
    std::string bufferFolder;
};

// A loaded mesh and how it was fitted (fitted = (original - fit.center) * fit.scale).
struct LoadedMesh {
    TriangleMesh mesh;
    MeshFit fit;
};

// bytes as a mesh of `format`; nameForMessages is the file errors name (and mesh.source).
Result<LoadedMesh> loadMeshFromMemory(std::string_view bytes, const std::string& nameForMessages, MeshFormat format,
                                      const MeshLoadOptions& options = {});

// The file at path by its extension; read as a regular file of at most limits::kMeshFileBytes (no
// FIFO, device or folder is opened blocking or read). A .gltf's external buffers come from its folder.
Result<LoadedMesh> loadMeshWithFit(const std::string& path);
Result<TriangleMesh> loadMesh(const std::string& path);

// A preset's "mesh" setting, relative to the preset's folder (or a path to a mesh file: folder ""),
// loaded as loadMesh loads it; null for an empty setting. The one resolution the command line, the
// editor's preview and its export share.
Result<std::shared_ptr<const TriangleMesh>> loadMeshShared(const std::string& setting, const std::string& folder = "");

}  // namespace relevo
