// Hostile meshes (tests/hostile/meshes/, written by make_hostile_meshes.py there): each refused with its
// error code, the file's name and the place (an OBJ's line, a glTF's JSON pointer), within a time
// bound, without allocating what the file declares. FIFOs and folders where a mesh is expected are made
// here (not kept in git).
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/mesh/mesh_loader.h"
#include "core/limits.h"
#include "tests/support/files.h"

namespace relevo {
namespace {

namespace fs = std::filesystem;

std::string hostile(const std::string& name) { return std::string(RELEVO_HOSTILE_DIR) + "/meshes/" + name; }

// 1 s per file, raised for sanitizer builds with RELEVO_HOSTILE_TIME_LIMIT_S as the other hostile tests do.
double timeLimit() {
    if (const char* s = std::getenv("RELEVO_HOSTILE_TIME_LIMIT_S"); s && *s) return std::max(1.0, std::atof(s));
    return 1.0;
}

struct Expected {
    const char* file;
    ErrorCode code;
    int line;             // 0: none expected
    const char* pointer;  // "": none expected
    const char* says;     // a piece of the message
};

class HostileMesh : public ::testing::TestWithParam<Expected> {};

TEST_P(HostileMesh, RefusedWithPlace) {
    const Expected& e = GetParam();
    const std::string path = hostile(e.file);
    const auto start = std::chrono::steady_clock::now();
    const Result<TriangleMesh> r = loadMesh(path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(r.ok());
    const Diagnostic& d = r.error();
    EXPECT_EQ(d.code, e.code) << formatDiagnostic(d);
    EXPECT_EQ(d.file, path) << formatDiagnostic(d);
    EXPECT_EQ(d.line, e.line) << formatDiagnostic(d);
    EXPECT_EQ(d.pointer, e.pointer) << formatDiagnostic(d);
    EXPECT_NE(d.message.find(e.says), std::string::npos) << formatDiagnostic(d);
    EXPECT_LT(seconds, timeLimit());
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, HostileMesh,
    ::testing::Values(
        Expected{"nan_vertex.obj", ErrorCode::Mesh, 3, "", "'nan' is not a finite number"},
        Expected{"index_out_of_range.obj", ErrorCode::Mesh, 8, "", "refers to position (v) 9, but 3 are defined"},
        Expected{"no_uvs.obj", ErrorCode::Mesh, 4, "", "the mesh has no texture coordinates (vt); Relevo's materials need uvs"},
        Expected{"truncated.obj", ErrorCode::Mesh, 7, "", "corner 3 has no texture coordinate"},
        Expected{"huge_polygon.obj", ErrorCode::Mesh, 7, "", "more than the limit of 256"},
        Expected{"free_form.obj", ErrorCode::Mesh, 7, "", "free-form"},
        Expected{"huge_triangles_tiny_buffer.gltf", ErrorCode::Limit, 0, "/meshes/0/primitives/0/indices", "100000000 triangles"},
        Expected{"million_triangles_tiny_buffer.gltf", ErrorCode::Mesh, 0, "/accessors/2", "need more than the 12 bytes"},
        Expected{"index_out_of_range.gltf", ErrorCode::Mesh, 0, "/meshes/0/primitives/0/indices", "index 2 is 7, but POSITION has 3"},
        Expected{"nan_vertex.gltf", ErrorCode::Mesh, 0, "/meshes/0/primitives/0/attributes/POSITION", "vertex 1: the position is not finite"},
        Expected{"no_uvs.gltf", ErrorCode::Mesh, 0, "/meshes/0/primitives/0/attributes", "no TEXCOORD_0"},
        Expected{"lines.gltf", ErrorCode::Mesh, 0, "/meshes/0/primitives/0/mode", "only TRIANGLES"},
        Expected{"view_past_buffer.gltf", ErrorCode::Mesh, 0, "/bufferViews/2", "runs past the end of buffer 0"},
        Expected{"escape_buffer.gltf", ErrorCode::Mesh, 0, "/buffers/0/uri", "'..'"},
        Expected{"escape_buffer_encoded.gltf", ErrorCode::Mesh, 0, "/buffers/0/uri", "'..'"},
        Expected{"absolute_buffer.gltf", ErrorCode::Mesh, 0, "/buffers/0/uri", "absolute path"},
        Expected{"url_buffer.gltf", ErrorCode::Mesh, 0, "/buffers/0/uri", "URL"},
        Expected{"huge_byte_length.gltf", ErrorCode::Limit, 0, "/buffers/0/byteLength", "more than the limit"},
        Expected{"node_cycle.gltf", ErrorCode::Mesh, 0, "/nodes/1/children/0", "reached twice"},
        Expected{"draco.gltf", ErrorCode::Mesh, 0, "/extensionsRequired/0", "KHR_draco_mesh_compression"},
        Expected{"deep_json.gltf", ErrorCode::Limit, 0, "", "nested deeper"},
        Expected{"bad_syntax.gltf", ErrorCode::Syntax, 66, "", "not JSON"},
        Expected{"truncated.glb", ErrorCode::Mesh, 0, "", "truncated"}),
    [](const ::testing::TestParamInfo<Expected>& param) {
        std::string name = param.param.file;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    });

TEST(HostileMeshFiles, MissingBufferFileNamesTheBuffer) {
    const Result<TriangleMesh> r = loadMesh(hostile("missing_buffer.gltf"));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::FileMissing) << formatDiagnostic(r.error());
    EXPECT_EQ(r.error().file, hostile("not_here.bin"));
}

TEST(HostileMeshFiles, FifoFolderAndDeviceAreRefusedBeforeReading) {
    test::TempDir dir;
    const fs::path fifo = dir.path() / "pipe.obj";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fs::create_directory(dir.path() / "folder.gltf");
    for (const std::string& path : {fifo.string(), (dir.path() / "folder.gltf").string()}) {
        const auto start = std::chrono::steady_clock::now();
        const Result<TriangleMesh> r = loadMesh(path);
        ASSERT_FALSE(r.ok()) << path;
        EXPECT_EQ(r.error().code, ErrorCode::NotRegularFile) << formatDiagnostic(r.error());
        EXPECT_EQ(r.error().file, path);
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), timeLimit());
    }
    // A FIFO as a .gltf's external buffer: refused the same way, naming the buffer file.
    ASSERT_EQ(::mkfifo((dir.path() / "pipe.bin").c_str(), 0600), 0);
    std::string gltf = test::readBytes(hostile("missing_buffer.gltf"));
    gltf.replace(gltf.find("not_here.bin"), 12, "pipe.bin");
    test::writeBytes(dir.path() / "fifo_buffer.gltf", gltf);
    const Result<TriangleMesh> r = loadMesh((dir.path() / "fifo_buffer.gltf").string());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::NotRegularFile) << formatDiagnostic(r.error());
    EXPECT_EQ(r.error().file, (dir.path() / "pipe.bin").string());
}

TEST(HostileMeshFiles, ExternalBuffersAreRefusedFromMemory) {
    const std::string text = test::readBytes(hostile("missing_buffer.gltf"));
    const Result<LoadedMesh> r = loadMeshFromMemory(text, "memory.gltf", MeshFormat::Gltf);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().pointer, "/buffers/0/uri");
    EXPECT_EQ(r.error().file, "memory.gltf");
}

TEST(HostileMeshFiles, OversizedBytesAreRefusedBeforeParsing) {
    const std::string big(limits::kMeshFileBytes + 1, ' ');
    const Result<LoadedMesh> r = loadMeshFromMemory(big, "big.obj", MeshFormat::Obj);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::FileTooLarge);
}

}  // namespace
}  // namespace relevo
