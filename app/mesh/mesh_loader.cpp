// Dispatch on the format, then what every mesh goes through: check, fit, displacement directions,
// final check (app/mesh/mesh_loader.h).
#include "app/mesh/mesh_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "app/mesh/mesh_readers.h"
#include "core/atomic_file.h"
#include "core/limits.h"

namespace relevo {

std::optional<MeshFormat> meshFormatOfPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") return MeshFormat::Obj;
    if (ext == ".gltf") return MeshFormat::Gltf;
    if (ext == ".glb") return MeshFormat::Glb;
    return std::nullopt;
}

Result<LoadedMesh> loadMeshFromMemory(std::string_view bytes, const std::string& nameForMessages, MeshFormat format,
                                      const MeshLoadOptions& options) {
    if (bytes.size() > limits::kMeshFileBytes)
        return Diagnostic::error(ErrorCode::FileTooLarge, "file larger than the limit of " + std::to_string(limits::kMeshFileBytes) + " bytes")
            .inFile(nameForMessages);
    Result<TriangleMesh> read = format == MeshFormat::Obj ? mesh_detail::readObj(bytes, nameForMessages)
                                                          : mesh_detail::readGltf(bytes, nameForMessages, format == MeshFormat::Glb, options);
    if (!read) return std::move(read).error();
    LoadedMesh loaded{std::move(read).value(), {}};
    TriangleMesh& mesh = loaded.mesh;
    mesh.source = nameForMessages;
    if (Status s = checkMesh(mesh, false); !s) return std::move(s).error();
    Result<MeshFit> fit = fitToUnitSphere(mesh);
    if (!fit) return std::move(fit).error();
    loaded.fit = *fit;
    computeDisplaceDirections(mesh);
    // The readers' normals and tangents are complete; this is the promise the renderer relies on.
    if (Status s = checkMesh(mesh, true); !s) return Diagnostic::error(ErrorCode::Internal, "loaded mesh failed its check: " + s.error().message).inFile(nameForMessages);
    return loaded;
}

Result<LoadedMesh> loadMeshWithFit(const std::string& path) {
    const std::optional<MeshFormat> format = meshFormatOfPath(path);
    if (!format)
        return Diagnostic::error(ErrorCode::Mesh, "not a mesh file Relevo reads: the name must end in .obj, .gltf or .glb").inFile(path);
    Result<std::string> bytes = readFile(path, limits::kMeshFileBytes);
    if (!bytes) return std::move(bytes).error();
    MeshLoadOptions options;
    options.bufferFolder = std::filesystem::path(path).parent_path().string();
    if (options.bufferFolder.empty()) options.bufferFolder = ".";
    return loadMeshFromMemory(*bytes, path, *format, options);
}

Result<TriangleMesh> loadMesh(const std::string& path) {
    Result<LoadedMesh> loaded = loadMeshWithFit(path);
    if (!loaded) return std::move(loaded).error();
    return std::move(loaded->mesh);
}

Result<std::shared_ptr<const TriangleMesh>> loadMeshShared(const std::string& setting, const std::string& folder) {
    if (setting.empty()) return std::shared_ptr<const TriangleMesh>();
    Result<TriangleMesh> mesh = loadMesh((std::filesystem::path(folder) / setting).lexically_normal().string());
    if (!mesh) return std::move(mesh).error();
    return std::make_shared<const TriangleMesh>(std::move(*mesh));
}

}  // namespace relevo
