// OBJ through tinyobjloader, after a pre-scan of every line (app/mesh/mesh_readers.h).
// tinyobjloader skips what it cannot parse without saying where (a bad number reads as 0, a face
// index out of range drops the face), so the pre-scan checks each statement's syntax, every number
// (finite, within float), every face reference (defined before it, as OBJ requires) and the limits,
// and names the line; tinyobjloader then parses a file known to be well formed. Material libraries
// (mtllib, .mtl) are not read: Relevo's material is the preset. Lines (l) and points (p) are skipped.
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <unordered_map>

#include <tiny_obj_loader.h>

#include "app/mesh/mesh_readers.h"
#include "core/limits.h"

namespace relevo::mesh_detail {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t'; }

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// What the pre-scan learned: counts for the readers' limits and whether faces carry normals.
struct ObjScan {
    std::size_t positions = 0, texcoords = 0, normals = 0, triangles = 0, corners = 0;
    bool faceHasNormals = false;
};

class Scanner {
public:
    explicit Scanner(const std::string& name) : name_(name) {}

    Status scan(std::string_view text, ObjScan& out) {
        int lineNumber = 0;
        int firstFaceLine = 0;
        std::size_t pos = 0;
        while (pos < text.size()) {
            std::size_t end = text.find('\n', pos);
            if (end == std::string_view::npos) end = text.size();
            std::string_view line = text.substr(pos, end - pos);
            pos = end + 1;
            ++lineNumber;
            line_ = lineNumber;
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            for (const char c : line)
                if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
                    return fail("a control character (byte " + std::to_string(static_cast<unsigned char>(c)) + ") in the line");
            const std::vector<std::string_view> t = tokens(line);
            if (t.empty() || t[0][0] == '#') continue;
            const std::string_view key = t[0];
            if (key == "v") {
                if (t.size() != 4 && t.size() != 5 && t.size() != 7) return fail("'v' takes x y z, x y z w or x y z r g b");
                if (Status s = numbers(t); !s) return s;
                if (++out.positions > limits::kMeshVertices) return limit("positions (v)", limits::kMeshVertices);
            } else if (key == "vt") {
                if (t.size() < 2 || t.size() > 4) return fail("'vt' takes u, u v or u v w");
                if (Status s = numbers(t); !s) return s;
                if (++out.texcoords > limits::kMeshVertices) return limit("texture coordinates (vt)", limits::kMeshVertices);
            } else if (key == "vn") {
                if (t.size() != 4) return fail("'vn' takes x y z");
                if (Status s = numbers(t); !s) return s;
                if (++out.normals > limits::kMeshVertices) return limit("normals (vn)", limits::kMeshVertices);
            } else if (key == "f") {
                const std::size_t n = t.size() - 1;
                if (n < 3) return fail("a face needs at least 3 corners");
                if (n > limits::kObjPolygonVertices)
                    return fail("a face of " + std::to_string(n) + " corners, more than the limit of " + std::to_string(limits::kObjPolygonVertices));
                for (std::size_t c = 1; c < t.size(); ++c) {
                    bool hasNormal = false;
                    if (Status s = corner(t[c], c, out, hasNormal); !s) return s;
                    if (firstFaceLine == 0) {
                        firstFaceLine = lineNumber;
                        out.faceHasNormals = hasNormal;
                    } else if (hasNormal != out.faceHasNormals) {
                        return fail("corner " + std::to_string(c) + (hasNormal ? " has" : " has no") + " normal (v/vt/vn) while line " +
                                    std::to_string(firstFaceLine) + "'s faces have " + (hasNormal ? "none" : "one") +
                                    "; give every corner a normal or none");
                    }
                }
                out.triangles += n - 2;
                out.corners += n;
                if (out.triangles > limits::kMeshTriangles) return limit("triangles", limits::kMeshTriangles);
            } else if (key == "o" || key == "g" || key == "s" || key == "usemtl" || key == "mtllib" || key == "l" || key == "p" ||
                       key == "mg" || key == "bevel" || key == "c_interp" || key == "d_interp" || key == "lod" || key == "usemap" ||
                       key == "maplib" || key == "shadow_obj" || key == "trace_obj" || key == "ctech" || key == "stech") {
                continue;  // groups, smoothing, materials, lines, points, render attributes: not geometry Relevo draws
            } else if (key == "vp" || key == "cstype" || key == "deg" || key == "bmat" || key == "step" || key == "curv" ||
                       key == "curv2" || key == "surf" || key == "parm" || key == "trim" || key == "hole" || key == "scrv" ||
                       key == "sp" || key == "end" || key == "con") {
                return fail("free-form curves and surfaces ('" + std::string(key) + "') are not supported; export polygons");
            } else {
                return fail("unknown statement '" + std::string(key.substr(0, 40)) + "'");
            }
        }
        if (out.triangles == 0) return Diagnostic::error(ErrorCode::Mesh, "the file has no faces (f)").inFile(name_);
        if (out.texcoords == 0)
            return Diagnostic::error(ErrorCode::Mesh, "the mesh has no texture coordinates (vt); Relevo's materials need uvs").inFile(name_);
        return {};
    }

private:
    Status fail(std::string message) const { return Diagnostic::error(ErrorCode::Mesh, std::move(message)).inFile(name_).atLine(line_); }
    Status limit(const char* what, std::size_t cap) const {
        return Diagnostic::error(ErrorCode::Limit, std::string("more ") + what + " than the limit of " + std::to_string(cap)).inFile(name_).atLine(line_);
    }

    // Every token after the keyword a finite number that a float holds.
    Status numbers(const std::vector<std::string_view>& t) const {
        for (std::size_t i = 1; i < t.size(); ++i) {
            std::string_view s = t[i];
            if (s.size() > 1 && s[0] == '+') s.remove_prefix(1);
            double x = 0.0;
            const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x, std::chars_format::general);
            if (ec != std::errc() || ptr != s.data() + s.size())
                return fail("'" + std::string(t[i].substr(0, 40)) + "' is not a number");
            if (!std::isfinite(x) || std::abs(x) > static_cast<double>(std::numeric_limits<float>::max()))
                return fail("'" + std::string(t[i].substr(0, 40)) + "' is not a finite number a float holds");
        }
        return {};
    }

    // One index of a face corner: a non-zero integer, negative counting back from the last defined.
    Status index(std::string_view s, std::size_t defined, const char* what, std::size_t cornerNumber) const {
        long long i = 0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
        if (ec != std::errc() || ptr != s.data() + s.size() || i == 0)
            return fail("corner " + std::to_string(cornerNumber) + ": '" + std::string(s.substr(0, 40)) + "' is not a " + what + " index");
        const long long resolved = i > 0 ? i : static_cast<long long>(defined) + i + 1;
        if (resolved < 1 || resolved > static_cast<long long>(defined))
            return fail("corner " + std::to_string(cornerNumber) + " refers to " + what + " " + std::to_string(i) + ", but " +
                        std::to_string(defined) + " are defined before this line");
        return {};
    }

    // "v/vt" or "v/vt/vn": uvs are required on every corner.
    Status corner(std::string_view s, std::size_t c, const ObjScan& counts, bool& hasNormal) const {
        const std::size_t a = s.find('/');
        const std::size_t b = a == std::string_view::npos ? a : s.find('/', a + 1);
        if (Status st = index(s.substr(0, a), counts.positions, "position (v)", c); !st) return st;
        const std::string_view vt = a == std::string_view::npos ? std::string_view() : s.substr(a + 1, b == std::string_view::npos ? b : b - a - 1);
        if (vt.empty()) {
            if (counts.texcoords == 0)
                return Diagnostic::error(ErrorCode::Mesh, "the mesh has no texture coordinates (vt); Relevo's materials need uvs").inFile(name_).atLine(line_);
            return fail("corner " + std::to_string(c) + " has no texture coordinate (v/vt); Relevo's materials need uvs on every corner");
        }
        if (Status st = index(vt, counts.texcoords, "texture coordinate (vt)", c); !st) return st;
        hasNormal = b != std::string_view::npos;
        if (hasNormal) {
            if (s.find('/', b + 1) != std::string_view::npos) return fail("corner " + std::to_string(c) + ": more than three indices");
            if (Status st = index(s.substr(b + 1), counts.normals, "normal (vn)", c); !st) return st;
        }
        return {};
    }

    const std::string& name_;
    int line_ = 0;
};

struct CornerKey {
    int v, vt, vn;
    bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
    std::size_t operator()(const CornerKey& k) const {
        return (static_cast<std::size_t>(static_cast<std::uint32_t>(k.v)) * 0x9E3779B97F4A7C15ull) ^
               (static_cast<std::size_t>(static_cast<std::uint32_t>(k.vt)) * 0xC2B2AE3D27D4EB4Full) ^ static_cast<std::uint32_t>(k.vn);
    }
};

}  // namespace

Result<TriangleMesh> readObj(std::string_view bytes, const std::string& name) {
    ObjScan scan;
    if (Status s = Scanner(name).scan(bytes, scan); !s) return std::move(s).error();

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream in{std::string(bytes)};
    // No MaterialReader: mtllib lines are not followed, no other file is opened.
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, true, false))
        return Diagnostic::error(ErrorCode::Mesh, "tinyobjloader: " + err.substr(0, 200)).inFile(name);

    TriangleMesh mesh;
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> vertexOf;
    vertexOf.reserve(scan.corners);
    mesh.indices.reserve(3 * scan.triangles);
    const auto fetch = [](const std::vector<tinyobj::real_t>& a, int i, int n, std::size_t k) { return a[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + k]; };
    for (const tinyobj::shape_t& shape : shapes)
        for (const tinyobj::index_t& c : shape.mesh.indices) {
            // The pre-scan made every index valid; tinyobjloader resolved negative ones.
            if (c.vertex_index < 0 || c.texcoord_index < 0 || static_cast<std::size_t>(c.vertex_index) * 3 + 2 >= attrib.vertices.size() ||
                static_cast<std::size_t>(c.texcoord_index) * 2 + 1 >= attrib.texcoords.size() ||
                (scan.faceHasNormals && (c.normal_index < 0 || static_cast<std::size_t>(c.normal_index) * 3 + 2 >= attrib.normals.size())))
                return Diagnostic::error(ErrorCode::Internal, "tinyobjloader returned an index the pre-scan did not check").inFile(name);
            const CornerKey key{c.vertex_index, c.texcoord_index, scan.faceHasNormals ? c.normal_index : -1};
            const auto [it, inserted] = vertexOf.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
            if (inserted) {
                mesh.positions.emplace_back(fetch(attrib.vertices, key.v, 3, 0), fetch(attrib.vertices, key.v, 3, 1), fetch(attrib.vertices, key.v, 3, 2));
                mesh.uvs.emplace_back(fetch(attrib.texcoords, key.vt, 2, 0), fetch(attrib.texcoords, key.vt, 2, 1));
                if (scan.faceHasNormals)
                    mesh.normals.emplace_back(fetch(attrib.normals, key.vn, 3, 0), fetch(attrib.normals, key.vn, 3, 1), fetch(attrib.normals, key.vn, 3, 2));
            }
            mesh.indices.push_back(it->second);
        }
    if (mesh.indices.empty()) return Diagnostic::error(ErrorCode::Mesh, "every face is degenerate (tinyobjloader kept none)").inFile(name);
    // OBJ's vertex is its position (v): a corner split only by its uv is no crease.
    if (mesh.normals.empty()) computeNormals(mesh, NormalSharing::PerPosition);
    else normalizeNormals(mesh, NormalSharing::PerPosition);
    computeTangents(mesh);
    return mesh;
}

}  // namespace relevo::mesh_detail
