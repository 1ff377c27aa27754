// libFuzzer target: bytes → loadMeshFromMemory (app/mesh) as OBJ, .gltf or .glb, told by the content
// (a .glb starts with "glTF", a .gltf with '{' after any whitespace, anything else is read as OBJ) so the
// seeds are plain mesh files. No external buffer is ever opened (no buffer folder). Invariants on every
// accepted mesh: it passes checkMesh complete, its farthest vertex is at distance 1, and every vertex at
// one position has the same displacement direction.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <unordered_map>

#include "app/mesh/mesh_loader.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
    std::fprintf(stderr, "relevo_fuzz_mesh: invariant broken: %s %s\n", what, detail.c_str());
    std::abort();
}

relevo::MeshFormat sniff(std::string_view bytes) {
    if (bytes.substr(0, 4) == "glTF") return relevo::MeshFormat::Glb;
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    if (first != std::string_view::npos && bytes[first] == '{') return relevo::MeshFormat::Gltf;
    return relevo::MeshFormat::Obj;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const relevo::Result<relevo::LoadedMesh> loaded = relevo::loadMeshFromMemory(bytes, "fuzz-input", sniff(bytes));
    if (!loaded) {
        if (loaded.error().code == relevo::ErrorCode::Internal) fail("internal error", relevo::formatDiagnostic(loaded.error()));
        return 0;
    }
    const relevo::TriangleMesh& m = loaded->mesh;
    if (relevo::Status s = relevo::checkMesh(m, true); !s) fail("checkMesh", s.error().message);
    float farthest = 0.0f;
    for (const glm::vec3& p : m.positions) farthest = std::max(farthest, glm::length(p));
    if (std::abs(farthest - 1.0f) > 1e-4f) fail("fit", std::to_string(farthest));
    std::unordered_map<std::string, glm::vec3> directionAt;
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        glm::vec3 p = m.positions[i];
        for (int k = 0; k < 3; ++k)
            if (p[k] == 0.0f) p[k] = 0.0f;  // -0 and +0 are one position
        const auto [it, inserted] = directionAt.try_emplace(std::string(reinterpret_cast<const char*>(&p), sizeof p), m.displaceDirections[i]);
        if (!inserted && it->second != m.displaceDirections[i]) fail("displacement direction differs at one position", std::to_string(i));
    }
    return 0;
}
