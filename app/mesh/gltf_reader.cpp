// glTF 2.0 (.gltf, .glb) through tinygltf (app/mesh/mesh_readers.h). Before tinygltf sees the file:
// the GLB container's header and chunks, the JSON's nesting depth (nlohmann recurses), its syntax
// (with line and column), required extensions, and every buffer's URI and byteLength (embedded, or a
// file inside the .gltf's folder) are checked here; images, textures and samplers are dropped (Relevo
// does not use them, so none is decoded or opened). After it: every index into the model, every
// accessor against its bufferView and buffer sizes, and the counts against the limits, all before an
// array is allocated or a byte read. Meshes of the first scene (the default one) are merged with their
// nodes' transforms; a file without scenes gives its meshes untransformed.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <unordered_set>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "app/mesh/mesh_readers.h"
#include "core/atomic_file.h"
#include "core/json_text.h"
#include "core/limits.h"

namespace relevo::mesh_detail {
namespace {

using Json = nlohmann::json;

std::uint32_t readU32(std::string_view b, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);  // GLB is little-endian, as every machine Relevo runs on
    return v;
}

// The GLB container: its JSON text and the BIN chunk (header included, for reassembly), or why not.
struct GlbParts {
    std::string_view json;
    std::string_view binChunk;  // empty, or the 8-byte chunk header and its data
};
Result<GlbParts> splitGlb(std::string_view b, const std::string& name) {
    const auto bad = [&](const std::string& m) { return Diagnostic::error(ErrorCode::Mesh, "not a valid .glb: " + m).inFile(name); };
    if (b.size() < 20) return bad("the file is " + std::to_string(b.size()) + " bytes, shorter than the 20-byte header");
    if (b.substr(0, 4) != "glTF") return bad("it does not start with 'glTF'");
    if (readU32(b, 4) != 2) return bad("version " + std::to_string(readU32(b, 4)) + ", not 2");
    const std::uint64_t length = readU32(b, 8);
    if (length != b.size())
        return bad("the header says " + std::to_string(length) + " bytes, the file has " + std::to_string(b.size()) + " (truncated?)");
    const std::uint64_t jsonLength = readU32(b, 12);
    if (readU32(b, 16) != 0x4E4F534Au) return bad("the first chunk is not JSON");
    if (20 + jsonLength > length) return bad("the JSON chunk of " + std::to_string(jsonLength) + " bytes runs past the end of the file");
    GlbParts parts{b.substr(20, jsonLength), {}};
    std::uint64_t at = 20 + jsonLength;
    if (at < length) {
        if (at + 8 > length) return bad("a chunk header at byte " + std::to_string(at) + " runs past the end of the file");
        const std::uint64_t binLength = readU32(b, at);
        if (readU32(b, at + 4) != 0x004E4942u) return bad("the second chunk is not BIN");
        if (at + 8 + binLength > length) return bad("the BIN chunk of " + std::to_string(binLength) + " bytes runs past the end of the file");
        parts.binChunk = b.substr(at, 8 + binLength);
    }
    return parts;
}

// Extensions a file may require that change nothing Relevo reads (materials, texture transforms,
// quantized attributes, which the accessor reader converts).
bool extensionUnderstood(const std::string& e) {
    return e == "KHR_mesh_quantization" || e == "KHR_texture_transform" || e == "KHR_texture_basisu" || e.rfind("KHR_materials_", 0) == 0;
}

// "%2e%2e" → "..": the decoding tinygltf applies to a buffer's URI before opening it.
std::string percentDecoded(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) && std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i] == '+' ? ' ' : s[i];
        }
    }
    return out;
}

// Why a buffer URI may not be read (empty when it may): embedded data, or a file inside the folder.
std::string uriRefusal(const std::string& uri, bool externalAllowed) {
    if (uri.rfind("data:", 0) == 0) {
        if (uri.rfind("data:application/octet-stream;base64,", 0) != 0 && uri.rfind("data:application/gltf-buffer;base64,", 0) != 0)
            return "a data: URI that is not base64 application/octet-stream or application/gltf-buffer";
        return {};
    }
    const std::string path = percentDecoded(uri);
    if (path.empty()) return "an empty URI";
    if (path.find(':') != std::string::npos) return "a URL or drive path ('" + uri.substr(0, 80) + "'); only files beside the .gltf are read";
    if (path[0] == '/' || path[0] == '\\') return "an absolute path; only files beside the .gltf are read";
    if (path.find('\\') != std::string::npos || path.find('\0') != std::string::npos) return "a backslash or NUL in the path";
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t end = std::min(path.find('/', start), path.size());
        if (path.compare(start, end - start, "..") == 0) return "a path through '..', leaving the .gltf's folder";
        start = end + 1;
    }
    if (!externalAllowed) return "an external file, and external buffers are not read here (loading from memory)";
    return {};
}

// What tinygltf's file callbacks may reach: files under folder only, read with the size cap.
struct FileAccess {
    std::string folder;  // with a trailing '/'
    std::optional<Diagnostic> failure;
};
bool insideFolder(const std::string& path, const FileAccess& access) {
    return !access.folder.empty() && path.size() > access.folder.size() && path.compare(0, access.folder.size(), access.folder) == 0 &&
           uriRefusal(path.substr(access.folder.size()), true).empty();
}
bool fileExists(const std::string& path, void* user) { return insideFolder(path, *static_cast<FileAccess*>(user)); }
std::string expandFilePath(const std::string& path, void*) { return path; }  // no ~, no $VARIABLES
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto& access = *static_cast<FileAccess*>(user);
    if (!insideFolder(path, access)) return false;
    Result<std::string> bytes = readFile(path, limits::kMeshFileBytes);
    if (!bytes) {
        access.failure = std::move(bytes).error();
        if (err) *err = access.failure->message;
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}
bool writeWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }
bool noImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

// Checks on the JSON before tinygltf; returns it with images, textures and samplers removed.
Result<std::string> preparedJson(std::string_view text, const std::string& name, bool externalAllowed) {
    if (jsonNestingDepth(text) > limits::kMeshJsonDepth)
        return Diagnostic::error(ErrorCode::Limit, "JSON nested deeper than the limit of " + std::to_string(limits::kMeshJsonDepth)).inFile(name);
    if (firstInvalidUtf8(text) != std::string_view::npos) {
        int line = 0, column = 0;
        lineColumn(text, firstInvalidUtf8(text), line, column);
        return Diagnostic::error(ErrorCode::Syntax, "the JSON is not valid UTF-8").inFile(name).atLine(line, column);
    }
    Json root;
    try {
        root = Json::parse(text);
    } catch (const Json::parse_error& e) {
        int line = 0, column = 0;
        lineColumn(text, e.byte > 0 ? e.byte - 1 : 0, line, column);
        return Diagnostic::error(ErrorCode::Syntax, "not JSON: " + std::string(e.what()).substr(0, 200)).inFile(name).atLine(line, column);
    } catch (const Json::exception& e) {
        // e.g. out_of_range 406 for a number too large for a double (1e999); these carry no position.
        return Diagnostic::error(ErrorCode::Syntax, "not JSON: " + std::string(e.what()).substr(0, 200)).inFile(name);
    }
    const auto bad = [&](const std::string& pointer, const std::string& m) { return Diagnostic::error(ErrorCode::Mesh, m).inFile(name).at(pointer); };
    if (!root.is_object()) return bad("", "the glTF's JSON is not an object");
    if (root.contains("extensionsRequired") && root["extensionsRequired"].is_array())
        for (std::size_t i = 0; i < root["extensionsRequired"].size(); ++i) {
            const Json& e = root["extensionsRequired"][i];
            if (!e.is_string() || !extensionUnderstood(e.get<std::string>()))
                return bad("/extensionsRequired/" + std::to_string(i), "requires " + describeJson(e) + ", which Relevo does not support");
        }
    if (root.contains("buffers") && root["buffers"].is_array())
        for (std::size_t i = 0; i < root["buffers"].size(); ++i) {
            const Json& b = root["buffers"][i];
            const std::string at = "/buffers/" + std::to_string(i);
            if (!b.is_object()) continue;  // tinygltf reports it
            if (b.contains("byteLength") && b["byteLength"].is_number() &&
                !(b["byteLength"].get<double>() <= static_cast<double>(limits::kMeshFileBytes)))
                return Diagnostic::error(ErrorCode::Limit, "byteLength " + describeJson(b["byteLength"]) + " is more than the limit of " +
                                                               std::to_string(limits::kMeshFileBytes)).inFile(name).at(at + "/byteLength");
            if (b.contains("uri") && b["uri"].is_string())
                if (const std::string why = uriRefusal(b["uri"].get<std::string>(), externalAllowed); !why.empty())
                    return bad(at + "/uri", "the buffer is " + why);
        }
    for (const char* unused : {"images", "textures", "samplers"}) root.erase(unused);
    return root.dump();
}

std::string primitivePointer(int mesh, std::size_t primitive) {
    return "/meshes/" + std::to_string(mesh) + "/primitives/" + std::to_string(primitive);
}

// One mesh to merge, with its node's transform.
struct MeshInstance {
    int mesh;
    glm::dmat4 transform;
};

Result<glm::dmat4> localTransform(const tinygltf::Node& n, const std::string& at, const std::string& name) {
    glm::dmat4 m(1.0);
    if (n.matrix.size() == 16) {
        m = glm::make_mat4(n.matrix.data());  // column-major, as glTF stores it
    } else {
        if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
        if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
        if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    }
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return Diagnostic::error(ErrorCode::Mesh, "the node's transform is not finite").inFile(name).at(at);
    return m;
}

// The meshes the first scene reaches, each with its world transform (nodes checked for range and cycles).
Result<std::vector<MeshInstance>> sceneMeshes(const tinygltf::Model& model, const std::string& name) {
    std::vector<MeshInstance> out;
    if (model.scenes.empty()) {
        for (std::size_t i = 0; i < model.meshes.size(); ++i) out.push_back({static_cast<int>(i), glm::dmat4(1.0)});
        return out;
    }
    const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (static_cast<std::size_t>(sceneIndex) >= model.scenes.size())
        return Diagnostic::error(ErrorCode::Mesh, "scene " + std::to_string(sceneIndex) + " does not exist").inFile(name).at("/scene");
    struct Pending {
        int node;
        glm::dmat4 parent;
        int depth;
        std::string from;  // the pointer that names this node
    };
    std::vector<Pending> stack;
    const tinygltf::Scene& scene = model.scenes[static_cast<std::size_t>(sceneIndex)];
    for (std::size_t i = scene.nodes.size(); i-- > 0;)
        stack.push_back({scene.nodes[i], glm::dmat4(1.0), 1, "/scenes/" + std::to_string(sceneIndex) + "/nodes/" + std::to_string(i)});
    std::unordered_set<int> seen;
    while (!stack.empty()) {
        const Pending p = std::move(stack.back());
        stack.pop_back();
        if (p.node < 0 || static_cast<std::size_t>(p.node) >= model.nodes.size())
            return Diagnostic::error(ErrorCode::Mesh, "node " + std::to_string(p.node) + " does not exist").inFile(name).at(p.from);
        const std::string at = "/nodes/" + std::to_string(p.node);
        if (!seen.insert(p.node).second)
            return Diagnostic::error(ErrorCode::Mesh, "node " + std::to_string(p.node) + " is reached twice (a cycle, or a child of two parents)").inFile(name).at(p.from);
        if (p.depth > limits::kGltfNodeDepth)
            return Diagnostic::error(ErrorCode::Limit, "nodes nested deeper than the limit of " + std::to_string(limits::kGltfNodeDepth)).inFile(name).at(at);
        const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(p.node)];
        Result<glm::dmat4> local = localTransform(n, at, name);
        if (!local) return std::move(local).error();
        const glm::dmat4 world = p.parent * *local;
        if (n.mesh >= 0) {
            if (static_cast<std::size_t>(n.mesh) >= model.meshes.size())
                return Diagnostic::error(ErrorCode::Mesh, "mesh " + std::to_string(n.mesh) + " does not exist").inFile(name).at(at + "/mesh");
            out.push_back({n.mesh, world});
        }
        for (std::size_t c = n.children.size(); c-- > 0;) stack.push_back({n.children[c], world, p.depth + 1, at + "/children/" + std::to_string(c)});
    }
    return out;
}

// An accessor's place in its buffer, every offset checked against the sizes.
struct AccessorView {
    const unsigned char* data = nullptr;
    std::size_t count = 0, stride = 0;
    int componentType = 0, components = 0;
    bool normalized = false;
};

Result<AccessorView> viewAccessor(const tinygltf::Model& model, int index, const std::string& usedAt, const std::vector<int>& types,
                                  bool indices, const std::string& name) {
    const auto bad = [&](const std::string& pointer, const std::string& m) {
        return Diagnostic::error(ErrorCode::Mesh, m + " (used at " + usedAt + ")").inFile(name).at(pointer);
    };
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        return Diagnostic::error(ErrorCode::Mesh, "accessor " + std::to_string(index) + " does not exist").inFile(name).at(usedAt);
    const std::string at = "/accessors/" + std::to_string(index);
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    if (a.sparse.isSparse) return bad(at + "/sparse", "sparse accessors are not supported");
    if (std::find(types.begin(), types.end(), a.type) == types.end()) return bad(at + "/type", "the accessor's type is not the one this attribute takes");
    const int ct = a.componentType;
    const bool integerIndex = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    const bool attribute = ct == TINYGLTF_COMPONENT_TYPE_FLOAT || ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                           ct == TINYGLTF_COMPONENT_TYPE_SHORT || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    if (indices ? !integerIndex : !attribute) return bad(at + "/componentType", "componentType " + std::to_string(ct) + " is not allowed here");
    if (a.count == 0) return bad(at + "/count", "the accessor has no elements");
    if (a.count > (indices ? 3 * limits::kMeshTriangles : limits::kMeshVertices))
        return Diagnostic::error(ErrorCode::Limit, "count " + std::to_string(a.count) + " is more than the limit of " +
                                                       std::to_string(indices ? 3 * limits::kMeshTriangles : limits::kMeshVertices) + " (used at " + usedAt + ")")
            .inFile(name).at(at + "/count");
    if (a.bufferView < 0) return bad(at, "an accessor without a bufferView (all zeros) is not supported");
    if (static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) return bad(at + "/bufferView", "bufferView " + std::to_string(a.bufferView) + " does not exist");
    const std::string viewAt = "/bufferViews/" + std::to_string(a.bufferView);
    const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model.buffers.size()) return bad(viewAt + "/buffer", "buffer " + std::to_string(v.buffer) + " does not exist");
    const std::size_t bufferSize = model.buffers[static_cast<std::size_t>(v.buffer)].data.size();
    if (v.byteOffset > bufferSize || v.byteLength > bufferSize - v.byteOffset)
        return bad(viewAt, "the bufferView (offset " + std::to_string(v.byteOffset) + ", " + std::to_string(v.byteLength) +
                               " bytes) runs past the end of buffer " + std::to_string(v.buffer) + " (" + std::to_string(bufferSize) + " bytes)");
    AccessorView out;
    out.componentType = ct;
    out.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const std::size_t element = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(ct))) * static_cast<std::size_t>(out.components);
    out.stride = v.byteStride ? v.byteStride : element;
    if (out.stride < element || out.stride > 252) return bad(viewAt + "/byteStride", "byteStride " + std::to_string(v.byteStride) + " for elements of " + std::to_string(element) + " bytes");
    // The last element's end, in uint64: count is capped above, so nothing overflows.
    const std::uint64_t needed = static_cast<std::uint64_t>(a.count - 1) * out.stride + element;
    if (a.byteOffset > v.byteLength || needed > v.byteLength - a.byteOffset)
        return bad(at, std::to_string(a.count) + " elements of " + std::to_string(element) + " bytes (stride " + std::to_string(out.stride) +
                           ") from offset " + std::to_string(a.byteOffset) + " need more than the " + std::to_string(v.byteLength) +
                           " bytes of bufferView " + std::to_string(a.bufferView));
    out.data = model.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
    out.count = a.count;
    out.normalized = a.normalized;
    return out;
}

// Element i's component c as a float (normalized integers to [0, 1] or [-1, 1], glTF's rules).
double component(const AccessorView& a, std::size_t i, int c) {
    const unsigned char* p = a.data + i * a.stride;
    const auto get = [&](auto zero) {
        decltype(zero) x;
        std::memcpy(&x, p + static_cast<std::size_t>(c) * sizeof x, sizeof x);
        return x;
    };
    switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return static_cast<double>(get(0.0f));
        case TINYGLTF_COMPONENT_TYPE_BYTE: return a.normalized ? std::max(get(std::int8_t{0}) / 127.0, -1.0) : get(std::int8_t{0});
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return a.normalized ? get(std::uint8_t{0}) / 255.0 : get(std::uint8_t{0});
        case TINYGLTF_COMPONENT_TYPE_SHORT: return a.normalized ? std::max(get(std::int16_t{0}) / 32767.0, -1.0) : get(std::int16_t{0});
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return a.normalized ? get(std::uint16_t{0}) / 65535.0 : get(std::uint16_t{0});
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return static_cast<double>(get(std::uint32_t{0}));
    }
    return 0.0;
}

// Reads one primitive into part (positions and vectors in world space), after every check.
Status readPrimitive(const tinygltf::Model& model, const MeshInstance& inst, std::size_t pi, const std::string& name, TriangleMesh& part) {
    const tinygltf::Primitive& prim = model.meshes[static_cast<std::size_t>(inst.mesh)].primitives[pi];
    const std::string at = primitivePointer(inst.mesh, pi);
    const auto bad = [&](const std::string& pointer, const std::string& m) -> Status { return Diagnostic::error(ErrorCode::Mesh, m).inFile(name).at(pointer); };
    if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES)
        return bad(at + "/mode", "primitive mode " + std::to_string(prim.mode) + " (points, lines, strips or fans) is not supported; only TRIANGLES (4)");
    const auto attribute = [&](const char* key) { const auto it = prim.attributes.find(key); return it == prim.attributes.end() ? -1 : it->second; };
    const int posIndex = attribute("POSITION"), uvIndex = attribute("TEXCOORD_0"), nIndex = attribute("NORMAL"), tIndex = attribute("TANGENT");
    if (posIndex < 0) return bad(at + "/attributes", "the primitive has no POSITION");
    if (uvIndex < 0) return bad(at + "/attributes", "the primitive has no TEXCOORD_0; Relevo's materials need uvs");
    const std::string attrAt = at + "/attributes/";
    Result<AccessorView> pos = viewAccessor(model, posIndex, attrAt + "POSITION", {TINYGLTF_TYPE_VEC3}, false, name);
    if (!pos) return std::move(pos).error();
    const std::size_t n = pos->count;
    Result<AccessorView> uv = viewAccessor(model, uvIndex, attrAt + "TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, false, name);
    if (!uv) return std::move(uv).error();
    std::optional<AccessorView> nrm, tan, idx;
    if (nIndex >= 0) {
        Result<AccessorView> r = viewAccessor(model, nIndex, attrAt + "NORMAL", {TINYGLTF_TYPE_VEC3}, false, name);
        if (!r) return std::move(r).error();
        nrm = *r;
    }
    if (tIndex >= 0) {
        Result<AccessorView> r = viewAccessor(model, tIndex, attrAt + "TANGENT", {TINYGLTF_TYPE_VEC4}, false, name);
        if (!r) return std::move(r).error();
        tan = *r;
    }
    for (const auto& [key, view] : {std::pair{"TEXCOORD_0", &*uv}, {"NORMAL", nrm ? &*nrm : nullptr}, {"TANGENT", tan ? &*tan : nullptr}})
        if (view && view->count != n)
            return bad(attrAt + key, std::string(key) + " has " + std::to_string(view->count) + " elements, POSITION " + std::to_string(n));
    if (prim.indices >= 0) {
        Result<AccessorView> r = viewAccessor(model, prim.indices, at + "/indices", {TINYGLTF_TYPE_SCALAR}, true, name);
        if (!r) return std::move(r).error();
        idx = *r;
        if (idx->count % 3 != 0) return bad(at + "/indices", std::to_string(idx->count) + " indices, not a multiple of 3");
    } else if (n % 3 != 0) {
        return bad(attrAt + "POSITION", std::to_string(n) + " vertices without indices, not a multiple of 3");
    }

    const glm::dmat3 linear(inst.transform);
    const double det = glm::determinant(linear);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return bad(at, "the node that draws this mesh has a singular transform (a zero scale)");
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const auto finite3 = [](const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    part.positions.resize(n);
    part.uvs.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 p = glm::dvec3(inst.transform * glm::dvec4(component(*pos, i, 0), component(*pos, i, 1), component(*pos, i, 2), 1.0));
        const glm::dvec2 t(component(*uv, i, 0), component(*uv, i, 1));
        if (!finite3(p) || !(std::abs(p.x) <= 3e38 && std::abs(p.y) <= 3e38 && std::abs(p.z) <= 3e38))
            return bad(attrAt + "POSITION", "vertex " + std::to_string(i) + ": the position is not finite");
        if (!std::isfinite(t.x) || !std::isfinite(t.y) || std::abs(t.x) > 3e38 || std::abs(t.y) > 3e38)
            return bad(attrAt + "TEXCOORD_0", "vertex " + std::to_string(i) + ": the texture coordinate is not finite");
        part.positions[i] = glm::vec3(p);
        part.uvs[i] = glm::vec2(t.x, 1.0 - t.y);  // glTF's v runs down the image, Relevo's up
    }
    if (nrm) {
        part.normals.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec3 v = normalMatrix * glm::dvec3(component(*nrm, i, 0), component(*nrm, i, 1), component(*nrm, i, 2));
            if (!finite3(v) || glm::length(v) > 1e30) return bad(attrAt + "NORMAL", "vertex " + std::to_string(i) + ": the normal is not finite");
            part.normals[i] = glm::vec3(v);
        }
    }
    if (tan) {
        part.tangents.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec3 v = linear * glm::dvec3(component(*tan, i, 0), component(*tan, i, 1), component(*tan, i, 2));
            const double w = component(*tan, i, 3);
            if (!finite3(v) || glm::length(v) > 1e30 || !std::isfinite(w)) return bad(attrAt + "TANGENT", "vertex " + std::to_string(i) + ": the tangent is not finite");
            // A mirroring transform flips the bitangent relative to cross(normal, tangent).
            part.tangents[i] = glm::vec4(glm::vec3(v), (w < 0.0) != (det < 0.0) ? -1.0f : 1.0f);
        }
    }
    const std::size_t corners = idx ? idx->count : n;
    part.indices.resize(corners);
    for (std::size_t i = 0; i < corners; ++i) {
        const double k = idx ? component(*idx, i, 0) : static_cast<double>(i);
        if (k >= static_cast<double>(n))
            return bad(at + "/indices", "index " + std::to_string(i) + " is " + formatNumber(k) + ", but POSITION has " + std::to_string(n) + " vertices");
        part.indices[i] = static_cast<std::uint32_t>(k);
    }
    if (det < 0.0)  // a mirroring transform turns counter-clockwise triangles clockwise
        for (std::size_t t = 0; t + 2 < corners; t += 3) std::swap(part.indices[t + 1], part.indices[t + 2]);
    // glTF's vertex is the unit of sharing: without normals the spec asks for flat ones, which
    // unshared vertices get from a per-vertex average.
    if (part.normals.empty()) computeNormals(part, NormalSharing::PerVertex);
    else normalizeNormals(part, NormalSharing::PerVertex);
    if (part.tangents.empty()) computeTangents(part);
    else orthonormalizeTangents(part);
    return {};
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) { to.insert(to.end(), from.begin(), from.end()); }

}  // namespace

Result<TriangleMesh> readGltf(std::string_view bytes, const std::string& name, bool binary, const MeshLoadOptions& options) {
    std::string_view jsonText = bytes;
    std::string_view binChunk;
    if (binary) {
        Result<GlbParts> parts = splitGlb(bytes, name);
        if (!parts) return std::move(parts).error();
        jsonText = parts->json;
        binChunk = parts->binChunk;
    }
    Result<std::string> json = preparedJson(jsonText, name, !options.bufferFolder.empty());
    if (!json) return std::move(json).error();

    FileAccess access;
    if (!options.bufferFolder.empty()) access.folder = options.bufferFolder + (options.bufferFolder.back() == '/' ? "" : "/");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&noImage, nullptr);
    loader.SetFsCallbacks(tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
    tinygltf::Model model;
    std::string err, warn;
    bool loaded = false;
    try {
        if (binary) {
            // The container again around the prepared JSON (padded to 4 bytes with spaces, as GLB asks).
            std::string glb(12, '\0'), chunk = *json;
            chunk.resize((chunk.size() + 3) / 4 * 4, ' ');
            const auto put = [&](std::uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
            put(static_cast<std::uint32_t>(chunk.size()));
            put(0x4E4F534Au);
            glb += chunk;
            glb.append(binChunk.data(), binChunk.size());
            const std::uint32_t header[3] = {0x46546C67u, 2u, static_cast<std::uint32_t>(glb.size())};
            std::memcpy(glb.data(), header, 12);
            loaded = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                                 static_cast<unsigned int>(glb.size()), options.bufferFolder);
        } else {
            loaded = loader.LoadASCIIFromString(&model, &err, &warn, json->data(), static_cast<unsigned int>(json->size()), options.bufferFolder);
        }
    } catch (const std::exception& e) {
        return Diagnostic::error(ErrorCode::Mesh, std::string("tinygltf: ") + e.what()).inFile(name);
    }
    if (access.failure) return std::move(*access.failure);  // a buffer file: its own name and reason
    if (!loaded) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
        return Diagnostic::error(ErrorCode::Mesh, "tinygltf: " + err.substr(0, 300)).inFile(name);
    }

    Result<std::vector<MeshInstance>> instances = sceneMeshes(model, name);
    if (!instances) return std::move(instances).error();
    // The totals against the limits first, from the accessors' declared counts, before any array.
    std::uint64_t vertices = 0, triangles = 0;
    for (const MeshInstance& inst : *instances) {
        const tinygltf::Mesh& m = model.meshes[static_cast<std::size_t>(inst.mesh)];
        for (std::size_t pi = 0; pi < m.primitives.size(); ++pi) {
            const tinygltf::Primitive& prim = m.primitives[pi];
            const auto count = [&](int accessor) -> std::uint64_t {
                return accessor >= 0 && static_cast<std::size_t>(accessor) < model.accessors.size() ? model.accessors[static_cast<std::size_t>(accessor)].count : 0;
            };
            const auto it = prim.attributes.find("POSITION");
            const int position = it == prim.attributes.end() ? -1 : it->second;
            vertices += count(position);
            triangles += count(prim.indices >= 0 ? prim.indices : position) / 3;
            if (vertices > limits::kMeshVertices || triangles > limits::kMeshTriangles)
                return Diagnostic::error(ErrorCode::Limit, "with this primitive the scene declares " + std::to_string(vertices) + " vertices and " +
                                                               std::to_string(triangles) + " triangles, more than the limits of " +
                                                               std::to_string(limits::kMeshVertices) + " and " + std::to_string(limits::kMeshTriangles))
                    .inFile(name).at(primitivePointer(inst.mesh, pi) + (prim.indices >= 0 && triangles > limits::kMeshTriangles ? "/indices" : "/attributes/POSITION"));
        }
    }
    TriangleMesh mesh;
    for (const MeshInstance& inst : *instances) {
        const tinygltf::Mesh& m = model.meshes[static_cast<std::size_t>(inst.mesh)];
        for (std::size_t pi = 0; pi < m.primitives.size(); ++pi) {
            TriangleMesh part;
            if (Status s = readPrimitive(model, inst, pi, name, part); !s) return std::move(s).error();
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            for (const std::uint32_t i : part.indices) mesh.indices.push_back(base + i);
            append(mesh.positions, part.positions);
            append(mesh.normals, part.normals);
            append(mesh.uvs, part.uvs);
            append(mesh.tangents, part.tangents);
        }
    }
    if (mesh.indices.empty()) return Diagnostic::error(ErrorCode::Mesh, "the first scene draws no mesh").inFile(name).at(model.scenes.empty() ? "/meshes" : "/scenes");
    return mesh;
}

}  // namespace relevo::mesh_detail
