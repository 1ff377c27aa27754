// The mesh loaders (app/mesh/): the three shipped meshes load complete, fitted and outward facing;
// an OBJ and a glTF (embedded and external buffer, and .glb) of one shape load to the same mesh; node
// transforms and formats by extension.
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include "app/mesh/mesh_loader.h"
#include "tests/support/files.h"

namespace relevo {
namespace {

std::string shipped(const std::string& name) { return std::string(RELEVO_SOURCE_DIR) + "/materials/meshes/" + name; }

// The area-weighted face normals point away from the centre and agree with the vertex normals.
void expectOutwardAndConsistent(const TriangleMesh& m) {
    double outward = 0.0;
    std::size_t disagree = 0;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        outward += glm::dot(n, (a + b + c) / 3.0f);
        if (glm::dot(n, m.normals[m.indices[3 * t]]) < 0.0f) ++disagree;
    }
    EXPECT_GT(outward, 0.0);
    EXPECT_EQ(disagree, 0u) << m.source;
}

// Every vertex at one position has the same displacement direction.
std::size_t expectSharedDirections(const TriangleMesh& m) {
    std::map<std::tuple<float, float, float>, glm::vec3> seen;
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        const auto key = std::make_tuple(m.positions[i].x, m.positions[i].y, m.positions[i].z);
        const auto [it, inserted] = seen.try_emplace(key, m.displaceDirections[i]);
        if (!inserted) {
            EXPECT_EQ(it->second, m.displaceDirections[i]) << "vertex " << i;
        }
    }
    return seen.size();
}

float farthest(const TriangleMesh& m) {
    float r = 0.0f;
    for (const glm::vec3& p : m.positions) r = std::max(r, glm::length(p));
    return r;
}

TEST(MeshLoader, ShippedRoundedBox) {
    const Result<LoadedMesh> r = loadMeshWithFit(shipped("rounded_box.obj"));
    ASSERT_TRUE(r.ok()) << formatDiagnostic(r.error());
    const TriangleMesh& m = r->mesh;
    EXPECT_EQ(m.triangleCount(), 3888u);   // 6 faces of 18 × 18 quads
    EXPECT_EQ(m.vertexCount(), 2166u);     // 6 × 19 × 19: every face its own uv island
    EXPECT_EQ(expectSharedDirections(m), 1946u);  // distinct positions: the islands meet at seams
    EXPECT_TRUE(checkMesh(m).ok());
    EXPECT_NEAR(farthest(m), 1.0f, 1e-6f);
    EXPECT_NEAR(r->fit.radius, std::sqrt(3.0) * 0.8 + 0.2, 1e-4);  // the corner sphere's far point
    expectOutwardAndConsistent(m);
}

TEST(MeshLoader, ShippedRock) {
    const Result<TriangleMesh> m = loadMesh(shipped("rock.glb"));
    ASSERT_TRUE(m.ok()) << formatDiagnostic(m.error());
    EXPECT_EQ(m->triangleCount(), 5120u);  // an icosphere of 4 subdivisions
    EXPECT_EQ(m->vertexCount(), 2929u);    // its 2562 positions, split where the box projection changes axis
    EXPECT_EQ(expectSharedDirections(*m), 2562u);
    EXPECT_NEAR(farthest(*m), 1.0f, 1e-6f);
    expectOutwardAndConsistent(*m);
}

TEST(MeshLoader, ShippedVase) {
    const Result<TriangleMesh> m = loadMesh(shipped("vase.obj"));
    ASSERT_TRUE(m.ok()) << formatDiagnostic(m.error());
    EXPECT_EQ(m->triangleCount(), 3744u);  // 48 segments × 40 rows, triangles at the two poles
    EXPECT_EQ(m->vertexCount(), 2007u);
    EXPECT_EQ(expectSharedDirections(*m), 1874u);
    EXPECT_NEAR(farthest(*m), 1.0f, 1e-6f);
    expectOutwardAndConsistent(*m);
    // No normals in the file: computed over positions, so the u seam is no crease.
    std::map<std::tuple<float, float, float>, glm::vec3> normalAt;
    for (std::size_t i = 0; i < m->vertexCount(); ++i) {
        const auto [it, inserted] = normalAt.try_emplace(std::make_tuple(m->positions[i].x, m->positions[i].y, m->positions[i].z), m->normals[i]);
        if (!inserted) {
            EXPECT_EQ(it->second, m->normals[i]);
        }
    }
}

// --- one shape as OBJ and as glTF --------------------------------------------------------------------

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[v >> (18 - 6 * k) & 63] : '=';
    }
    return out;
}

// A bent 3 × 3 grid: 9 vertices, 8 triangles, uvs = the grid coordinates.
struct Shape {
    std::vector<glm::vec3> p;
    std::vector<glm::vec2> uv;
    std::vector<std::uint32_t> idx;
};
Shape bentGrid() {
    Shape s;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            s.p.emplace_back(static_cast<float>(x), static_cast<float>(y), x == 1 ? 0.5f : 0.0f);
            s.uv.emplace_back(static_cast<float>(x) / 2.0f, static_cast<float>(y) / 2.0f);
        }
    for (std::uint32_t y = 0; y < 2; ++y)
        for (std::uint32_t x = 0; x < 2; ++x) {
            const std::uint32_t a = y * 3 + x;
            for (const std::uint32_t i : {a, a + 1, a + 4, a, a + 4, a + 3}) s.idx.push_back(i);
        }
    return s;
}

std::string objText(const Shape& s) {
    std::ostringstream o;
    for (const glm::vec3& p : s.p) o << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::vec2& t : s.uv) o << "vt " << t.x << ' ' << t.y << '\n';
    for (std::size_t t = 0; t < s.idx.size(); t += 3)
        o << "f " << s.idx[t] + 1 << '/' << s.idx[t] + 1 << ' ' << s.idx[t + 1] + 1 << '/' << s.idx[t + 1] + 1 << ' ' << s.idx[t + 2] + 1 << '/'
          << s.idx[t + 2] + 1 << '\n';
    return o.str();
}

// The glTF's buffer: positions, uvs (v flipped, glTF's convention), 16-bit indices.
std::string gltfBuffer(const Shape& s) {
    std::string b;
    const auto put = [&](const void* data, std::size_t n) { b.append(static_cast<const char*>(data), n); };
    for (const glm::vec3& p : s.p) put(&p, 12);
    for (const glm::vec2& t : s.uv) {
        const glm::vec2 flipped(t.x, 1.0f - t.y);
        put(&flipped, 8);
    }
    for (const std::uint32_t i : s.idx) {
        const auto v = static_cast<std::uint16_t>(i);
        put(&v, 2);
    }
    return b;
}

std::string gltfJson(const Shape& s, const std::string& bufferUri, std::size_t bufferBytes, const std::string& node = R"({"mesh":0})") {
    const std::size_t n = s.p.size();
    std::ostringstream o;
    o << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)" << node
      << R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2}]}],)"
      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" << n << R"(,"type":"VEC3"},)"
      << R"({"bufferView":1,"componentType":5126,"count":)" << n << R"(,"type":"VEC2"},)"
      << R"({"bufferView":2,"componentType":5123,"count":)" << s.idx.size() << R"(,"type":"SCALAR"}],)"
      << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << 12 * n << R"(},)"
      << R"({"buffer":0,"byteOffset":)" << 12 * n << R"(,"byteLength":)" << 8 * n << R"(},)"
      << R"({"buffer":0,"byteOffset":)" << 20 * n << R"(,"byteLength":)" << 2 * s.idx.size() << R"(}],)"
      << R"("buffers":[{"byteLength":)" << bufferBytes;
    if (!bufferUri.empty()) o << R"(,"uri":")" << bufferUri << '"';
    o << "}]}";
    return o.str();
}

std::string glb(const std::string& json, std::string bin) {
    std::string j = json;
    j.resize((j.size() + 3) / 4 * 4, ' ');
    bin.resize((bin.size() + 3) / 4 * 4, '\0');
    std::string out;
    const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    out += "glTF";
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + j.size() + 8 + bin.size()));
    u32(static_cast<std::uint32_t>(j.size()));
    out += "JSON" + j;
    u32(static_cast<std::uint32_t>(bin.size()));
    out += std::string("BIN\0", 4) + bin;
    return out;
}

// Vertex attributes keyed by position (the vertex order of the readers may differ).
void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b) {
    ASSERT_EQ(a.vertexCount(), b.vertexCount());
    ASSERT_EQ(a.triangleCount(), b.triangleCount());
    std::map<std::tuple<float, float, float>, std::size_t> at;
    for (std::size_t i = 0; i < b.vertexCount(); ++i) at[std::make_tuple(b.positions[i].x, b.positions[i].y, b.positions[i].z)] = i;
    for (std::size_t i = 0; i < a.vertexCount(); ++i) {
        const auto it = at.find(std::make_tuple(a.positions[i].x, a.positions[i].y, a.positions[i].z));
        ASSERT_NE(it, at.end()) << "vertex " << i;
        const std::size_t j = it->second;
        EXPECT_NEAR(glm::length(a.uvs[i] - b.uvs[j]), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::length(a.normals[i] - b.normals[j]), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(a.tangents[i] - b.tangents[j]), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(a.displaceDirections[i] - b.displaceDirections[j]), 0.0f, 1e-5f);
    }
}

TEST(MeshLoader, ObjAndGltfOfOneShapeAgree) {
    const Shape s = bentGrid();
    test::TempDir dir;
    test::writeBytes(dir.path() / "grid.obj", objText(s));
    const std::string buffer = gltfBuffer(s);
    test::writeBytes(dir.path() / "embedded.gltf", gltfJson(s, "data:application/octet-stream;base64," + base64(buffer), buffer.size()));
    test::writeBytes(dir.path() / "grid.bin", buffer);
    test::writeBytes(dir.path() / "external.gltf", gltfJson(s, "grid.bin", buffer.size()));
    test::writeBytes(dir.path() / "binary.glb", glb(gltfJson(s, "", buffer.size()), buffer));

    const Result<TriangleMesh> obj = loadMesh((dir.path() / "grid.obj").string());
    ASSERT_TRUE(obj.ok()) << formatDiagnostic(obj.error());
    EXPECT_EQ(obj->vertexCount(), 9u);
    EXPECT_EQ(obj->triangleCount(), 8u);
    for (const char* name : {"embedded.gltf", "external.gltf", "binary.glb"}) {
        SCOPED_TRACE(name);
        const Result<TriangleMesh> gltf = loadMesh((dir.path() / name).string());
        ASSERT_TRUE(gltf.ok()) << formatDiagnostic(gltf.error());
        expectSameMesh(*obj, *gltf);
    }
    // The uvs are the OBJ's as written: v up (the glTF's were flipped on the way in).
    for (std::size_t i = 0; i < obj->vertexCount(); ++i) EXPECT_GE(obj->tangents[i].x, 0.85f);  // +u runs along +x (tilted by the bend)
}

TEST(MeshLoader, NodeTransformsAreApplied) {
    const Shape s = bentGrid();
    test::TempDir dir;
    const std::string buffer = gltfBuffer(s);
    const std::string uri = "data:application/octet-stream;base64," + base64(buffer);
    test::writeBytes(dir.path() / "plain.gltf", gltfJson(s, uri, buffer.size()));
    // A parent rotating 90° about z (quaternion) and a child translating: fitting removes the
    // translation, so the result is the plain grid rotated.
    test::writeBytes(dir.path() / "moved.gltf",
                     gltfJson(s, uri, buffer.size(), R"({"rotation":[0,0,0.70710678,0.70710678],"children":[1]},{"mesh":0,"translation":[5,6,7]})"));
    // Mirrored: scale -1 in x flips the winding back to counter-clockwise and keeps normals outward.
    test::writeBytes(dir.path() / "mirrored.gltf", gltfJson(s, uri, buffer.size(), R"({"mesh":0,"scale":[-1,1,1]})"));
    const Result<TriangleMesh> plain = loadMesh((dir.path() / "plain.gltf").string());
    const Result<TriangleMesh> moved = loadMesh((dir.path() / "moved.gltf").string());
    const Result<TriangleMesh> mirrored = loadMesh((dir.path() / "mirrored.gltf").string());
    ASSERT_TRUE(plain.ok() && moved.ok() && mirrored.ok());
    for (std::size_t i = 0; i < plain->vertexCount(); ++i) {
        const glm::vec3 p = plain->positions[i], q = moved->positions[i];
        EXPECT_NEAR(q.x, -p.y, 1e-5f);
        EXPECT_NEAR(q.y, p.x, 1e-5f);
        EXPECT_NEAR(q.z, p.z, 1e-5f);
        const glm::vec3 m = mirrored->positions[i];
        EXPECT_NEAR(m.x, -p.x, 1e-5f);
        EXPECT_NEAR(mirrored->normals[i].x, -plain->normals[i].x, 1e-5f);
        EXPECT_NEAR(mirrored->normals[i].z, plain->normals[i].z, 1e-5f);
        // Mirrored geometry with unmirrored uvs: the handedness flips.
        EXPECT_EQ(mirrored->tangents[i].w, -plain->tangents[i].w);
    }
    const TriangleMesh& mm = *mirrored;
    for (std::size_t t = 0; t < mm.triangleCount(); ++t) {
        const glm::vec3 a = mm.positions[mm.indices[3 * t]], b = mm.positions[mm.indices[3 * t + 1]], c = mm.positions[mm.indices[3 * t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), mm.normals[mm.indices[3 * t]]), 0.0f);
    }
}

// The fuzzer's seeds (tests/fuzz/seeds/mesh/) are valid meshes; its finds (tests/fuzz/regressions/mesh-*)
// load or are refused, never with an internal error, by the same sniffing as tests/fuzz/fuzz_mesh.cpp.
TEST(MeshLoader, FuzzSeedsLoadAndRegressionsReplay) {
    const std::filesystem::path fuzz = std::filesystem::path(RELEVO_SOURCE_DIR) / "tests/fuzz";
    std::size_t seeds = 0;
    for (const auto& e : std::filesystem::directory_iterator(fuzz / "seeds/mesh")) {
        const Result<TriangleMesh> m = loadMesh(e.path().string());
        EXPECT_TRUE(m.ok()) << (m.ok() ? "" : formatDiagnostic(m.error()));
        ++seeds;
    }
    EXPECT_GE(seeds, 4u);
    for (const auto& e : std::filesystem::directory_iterator(fuzz / "regressions")) {
        if (e.path().filename().string().rfind("mesh-", 0) != 0) continue;
        const std::string bytes = test::readBytes(e.path());
        const std::size_t first = bytes.find_first_not_of(" \t\r\n");
        const MeshFormat format = bytes.rfind("glTF", 0) == 0                            ? MeshFormat::Glb
                                  : first != std::string::npos && bytes[first] == '{' ? MeshFormat::Gltf
                                                                                      : MeshFormat::Obj;
        const Result<LoadedMesh> m = loadMeshFromMemory(bytes, e.path().string(), format);
        if (!m.ok()) {
            EXPECT_NE(m.error().code, ErrorCode::Internal) << formatDiagnostic(m.error());
        }
    }
}

// A fuzzer find: a number too large for a double is nlohmann's out_of_range, not a parse_error; it
// escaped the loader and ended the process. Now a syntax error in the file like any other.
TEST(MeshLoader, ANumberTooLargeForADoubleIsASyntaxError) {
    for (const std::string& text : {std::string(R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 1e999}]})"),
                                   std::string("{\n \"accescors\": [\n 333333333333333e333G")}) {
        const Result<LoadedMesh> m = loadMeshFromMemory(text, "huge.gltf", MeshFormat::Gltf);
        ASSERT_FALSE(m.ok());
        EXPECT_EQ(m.error().code, ErrorCode::Syntax) << formatDiagnostic(m.error());
        EXPECT_EQ(m.error().file, "huge.gltf");
        EXPECT_NE(m.error().message.find("not JSON"), std::string::npos) << m.error().message;
    }
}

TEST(MeshLoader, FormatByExtension) {
    EXPECT_EQ(meshFormatOfPath("a/b.OBJ"), MeshFormat::Obj);
    EXPECT_EQ(meshFormatOfPath("x.gltf"), MeshFormat::Gltf);
    EXPECT_EQ(meshFormatOfPath("x.Glb"), MeshFormat::Glb);
    EXPECT_EQ(meshFormatOfPath("x.fbx"), std::nullopt);
    const Result<TriangleMesh> r = loadMesh("model.fbx");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Mesh);
    EXPECT_EQ(r.error().file, "model.fbx");
}

}  // namespace
}  // namespace relevo
