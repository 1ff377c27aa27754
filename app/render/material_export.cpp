// The shader-set export and the baked-map export shared by relevo export / relevo bake and the editor.
#include "app/render/material_export.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/render/export_programs.h"
#include "app/render/noise_tables.h"
#include "core/atomic_file.h"
#include "core/glsl_generator.h"
#include "core/patch_grid.h"
#include "core/surface.h"
#include "core/validate.h"

namespace relevo {
namespace {

struct ExportFile {
    std::string name;
    const std::string* text;
};

nlohmann::ordered_json uniformsJson(const std::vector<UniformValue>& values) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const UniformValue& u : values) {
        nlohmann::ordered_json entry;
        entry["name"] = u.name;
        entry["type"] = u.glslType;
        entry["value"] = u.value.size() == 1 ? nlohmann::ordered_json(u.value[0]) : nlohmann::ordered_json(u.value);
        list.push_back(entry);
    }
    return list;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = std::uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0u) |
                                (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0u);
        out += digits[n >> 18 & 63];
        out += digits[n >> 12 & 63];
        out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

// The exported programs read noise through kDefaultNoiseLookup; where that samples a table, the host
// uploads these texels (in uniforms.json, so the export keeps its file list) and binds them on the
// unit the GLSL declares (no uniform to set).
nlohmann::ordered_json noiseTableJson() {
    static_assert(kDefaultNoiseLookup == NoiseLookup::Texture2D, "export the table the default noise lookup reads");
    return nlohmann::ordered_json::array(
        {{{"name", "relevo_noiseTable"},
          {"type", "usampler2D"},
          {"unit", kNoiseTableUnit},
          {"target", "GL_TEXTURE_2D"},
          {"internalFormat", "GL_RGBA8UI"},
          {"size", {kNoiseTableWidth, kNoiseTableHeight}},
          {"upload", "glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 256, 257, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, the bytes of data)"},
          {"note", "Perlin's permutation tables for lib/noise.glsl: data is base64 of 256 x 257 RGBA8 texels, row 0 first "
                   "(rows 0-255 at (X, Y): P[P[X]+Y], P[P[X]+Y+1], P[P[X+1]+Y], P[P[X+1]+Y+1]; row 256 at i: P[i], P[i+1], 0, 0; "
                   "indices mod 256). Nearest filtering, one level. The programs declare layout(binding = unit): bind the "
                   "texture to that texture unit before drawing; no uniform needs setting."},
          {"data", base64(noiseTableTexels())}}});
}

std::vector<double> matrixValues(const glm::mat4& m) {
    std::vector<double> v;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) v.push_back(m[c][r]);
    return v;
}

namespace fs = std::filesystem;

// The folder an export replaces, absolute and without a trailing slash (so that it has a parent).
fs::path exportFolder(const std::string& dir) {
    fs::path folder = fs::absolute(dir).lexically_normal();
    if (!folder.has_filename()) folder = folder.parent_path();
    return folder;
}

std::string withoutTrailingSlash(std::string dir) {
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    return dir;
}

// Replaces every occurrence of from in text by to: messages name the folder the user asked for, not
// the temporary one that no longer exists.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
    return text;
}

// Only a folder holding nothing but files an export writes may be replaced: an export never deletes
// anything else (relevo export -o ~ must not empty the home folder).
// (A target's subfolder, e.g. vulkan/, only files such a target writes: app/render/export_programs.h.)
bool isEarlierExport(const fs::path& folder, const std::vector<ExportFile>& files, const std::string& prefix = "") {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = prefix + entry.path().filename().string();
        if (prefix.empty() && isExportTargetFolder(name) && entry.is_directory(ec) && !entry.is_symlink(ec)) {
            if (!isEarlierExport(entry.path(), files, name + "/")) return false;
            continue;
        }
        const bool known = name == "uniforms.json" || isExportTargetFile(name) ||
                           std::any_of(files.begin(), files.end(), [&](const ExportFile& f) { return f.name == name; });
        if (!known || !entry.is_regular_file(ec) || entry.is_symlink(ec)) return false;
    }
    return !ec;
}

// Why the export may not replace what is at folder ("" when it may, or nothing is there).
// "cannot export to 'dir': why".
Diagnostic exportFailure(ErrorCode code, const std::string& dir, const std::string& why) {
    return Diagnostic::error(code, "cannot export to '" + dir + "': " + why);
}

Status exportRefusal(const fs::path& folder, const std::string& dir, const std::vector<ExportFile>& files) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(folder, ec);
    if (status.type() == fs::file_type::not_found) return {};
    if (ec) return exportFailure(ErrorCode::FileIo, dir, ec.message());
    if (fs::is_symlink(status))
        return exportFailure(ErrorCode::WriteRefused, dir, "it is a symbolic link; refusing to replace it (--force replaces the link)");
    if (!fs::is_directory(status)) return exportFailure(ErrorCode::WriteRefused, dir, "it exists and is not a folder");
    if (!isEarlierExport(folder, files))
        return exportFailure(ErrorCode::WriteRefused, dir, "the folder holds files that are not a Relevo export's; refusing to replace it");
    return {};
}

// Every file of the export into staging, each through the one atomic writer.
Status writeExportFiles(const fs::path& staging, const std::vector<ExportFile>& files, const std::string& uniforms) {
    for (const ExportFile& f : files) {
        std::error_code ec;  // a target's subfolder
        if (fs::path(f.name).has_parent_path() && (fs::create_directories((staging / f.name).parent_path(), ec), ec))
            return exportFailure(ErrorCode::FileIo, (staging / f.name).parent_path().string(), ec.message());
        if (Status written = writeFileAtomically((staging / f.name).string(), *f.text); !written) return written;
    }
    return writeFileAtomically((staging / "uniforms.json").string(), uniforms);
}

// Puts the complete staging folder at folder; an earlier export there is moved aside first and
// removed only once the new one is in place (restored if that fails).
Status moveExportIntoPlace(const fs::path& staging, const fs::path& folder, const std::string& dir) {
    if (::rename(staging.c_str(), folder.c_str()) == 0) return {};  // nothing there, or an empty folder
    if (errno != ENOTEMPTY && errno != EEXIST) return exportFailure(ErrorCode::FileIo, dir, std::strerror(errno));
    std::string aside = (folder.parent_path() / ("." + folder.filename().string() + ".old-XXXXXX")).string();
    if (!::mkdtemp(aside.data()))
        return exportFailure(ErrorCode::FileIo, dir, std::string("cannot create a folder to move the earlier export to: ") + std::strerror(errno));
    if (::rename(folder.c_str(), aside.c_str()) != 0) {  // onto the empty folder mkdtemp made
        Diagnostic failed = exportFailure(ErrorCode::FileIo, dir, std::string("cannot move the earlier export aside: ") + std::strerror(errno));
        ::rmdir(aside.c_str());
        return failed;
    }
    if (::rename(staging.c_str(), folder.c_str()) != 0) {
        Diagnostic failed = exportFailure(ErrorCode::FileIo, dir, std::strerror(errno));
        ::rename(aside.c_str(), folder.c_str());
        return failed;
    }
    std::error_code ignored;
    fs::remove_all(aside, ignored);
    return {};
}

// All or nothing: the files go to a fresh folder beside dir (mkdtemp), which is renamed into place
// only when complete; on any failure it is removed and dir keeps the earlier export (or stays absent).
Status writeExportAllOrNothing(const std::string& dir, const std::vector<ExportFile>& files, const std::string& uniforms) {
    const fs::path folder = exportFolder(dir);
    if (Status refusal = exportRefusal(folder, dir, files); !refusal) return refusal;
    std::error_code ec;
    fs::create_directories(folder.parent_path(), ec);
    if (ec) return Diagnostic::error(ErrorCode::FileIo, "cannot create '" + folder.parent_path().string() + "': " + ec.message());
    std::string pattern = (folder.parent_path() / ("." + folder.filename().string() + ".new-XXXXXX")).string();
    if (!::mkdtemp(pattern.data()))
        return exportFailure(ErrorCode::FileIo, dir,
                             "cannot create a temporary folder in '" + folder.parent_path().string() + "': " + std::strerror(errno));
    const fs::path staging(pattern);
    Status status = writeExportFiles(staging, files, uniforms);
    if (status && ::chmod(staging.c_str(), 0755) != 0)  // mkdtemp's 0700 would hide the export from others
        status = exportFailure(ErrorCode::FileIo, dir, std::strerror(errno));
    if (status) status = moveExportIntoPlace(staging, folder, dir);
    if (!status) {
        Diagnostic error = std::move(status).error();
        error.message = replaced(error.message, staging.string(), withoutTrailingSlash(dir));
        fs::remove_all(staging, ec);
        return error;
    }
    return {};
}

}  // namespace

OrbitCamera defaultExportCamera(const RenderSettings& settings, bool mesh) {
    OrbitCamera camera;
    // The guaranteed bounds (applyDisplacementBounds), so no relief can leave the view.
    const double relief = settings.heightScale * std::max(std::abs(settings.heightBounds[0]), std::abs(settings.heightBounds[1]));
    const double extent = mesh ? 1.0 : surfaceMaxExtent(settings.surface, settings.shape);
    camera.distance = framingDistance(extent + relief, camera.fovYDegrees, 0.85);
    return camera;
}

Status exportShaderSet(const Graph& graph, const std::string& sourceName, const RenderSettings& settings, const OrbitCamera& camera,
                       const std::string& dir, const ExportTargetHook& targets) {
    const ValidatedGraph validated = validate(graph);
    if (!validated.ok) {
        // The first error's code: what is wrong with the graph (the caller printed validation already).
        ErrorCode code = ErrorCode::Internal;
        for (const Diagnostic& d : validated.diagnostics)
            if (d.severity == Severity::Error) {
                code = d.code;
                break;
            }
        return Diagnostic::error(code, "the graph is not valid");
    }
    const MaterialGlsl material = generateMaterial(graph, validated);
    auto tess = assembleProgram(ProgramKind::Tessellated, material, programVariant(settings));
    if (!tess) return std::move(tess).error();
    auto pom = assembleProgram(ProgramKind::Pom, material, programVariant(settings));
    if (!pom) return std::move(pom).error();
    auto bake = assembleProgram(ProgramKind::Bake, material, programVariant(settings));
    if (!bake) return std::move(bake).error();
    // The stages with explicit layouts (OpenGL), then the further targets' files (app/render/export_programs.h).
    auto shaders = exportShaderFiles({{"tessellated", tess->stages}, {"pom", pom->stages}, {"bake", bake->stages}}, exportSamplerUnits(material),
                                     targets);
    if (!shaders) return std::move(shaders).error();
    std::vector<ExportFile> files;
    for (const ExportedFile& f : *shaders) files.push_back({f.path, &f.bytes});

    // Every uniform with the value Relevo draws with; matrices for the given camera.
    const glm::mat4 identity(1.0f);
    const std::vector<UniformValue> frame{
        {"u_model", "mat4", matrixValues(identity)},
        {"u_modelInverse", "mat4", matrixValues(identity)},
        {"u_normalMatrix", "mat3", {1, 0, 0, 0, 1, 0, 0, 0, 1}},
        {"u_viewProjection", "mat4", matrixValues(camera.viewProjection(4.0 / 3.0))},
        {"u_cameraWorld", "vec3", {camera.eye().x, camera.eye().y, camera.eye().z}},
    };
    nlohmann::ordered_json doc;
    doc["format"] = "relevo-shader-export";
    doc["version"] = 1;
    doc["source"] = sourceName;
    doc["programs"] = {{"tessellated", {"tessellated.vert", "tessellated.tesc", "tessellated.tese", "tessellated.frag"}},
                       {"pom", {"pom.vert", "pom.tesc", "pom.tese", "pom.frag"}},
                       {"bake", {"bake.vert", "bake.frag"}}};
    // The whole patch grid (u_patchCount) in one draw; vertex k is corner k % 4 of patch k / 4.
    const std::array<int, 2> grid = requestedPatchGrid(settings);
    doc["draw"] = {{"primitive", "GL_PATCHES"}, {"patchVertices", 4}, {"vertices", 4 * grid[0] * grid[1]},
                   {"patches", {grid[0], grid[1]}}, {"instances", settings.instanceCount}};
    doc["material"] = uniformsJson(materialUniforms(graph, material));
    nlohmann::ordered_json samplers = nlohmann::ordered_json::array();
    for (const SamplerBinding& s : material.samplers)
        samplers.push_back({{"name", s.name}, {"node", s.node}, {"image", s.path}, {"unit", kFirstImageUnit + s.unit}});
    doc["images"] = samplers;
    doc["tessellated"] = uniformsJson(templateUniforms(ProgramKind::Tessellated, settings));
    doc["pom"] = uniformsJson(templateUniforms(ProgramKind::Pom, settings));
    // The bake program's own: the surface, the height scale and the target size (relevo bake's default).
    std::vector<UniformValue> bakeUniforms = templateUniforms(ProgramKind::Bake, settings);
    bakeUniforms.push_back({"u_bakeSize", "vec2", {1024, 1024}});
    doc["bake"] = uniformsJson(bakeUniforms);
    doc["frame"] = uniformsJson(frame);
    if (usesNoiseTable(material, kDefaultNoiseLookup)) doc["noiseTables"] = noiseTableJson();
    const std::string uniforms = doc.dump(2) + "\n";

    return writeExportAllOrNothing(dir, files, uniforms);  // its error names a file or folder
}

Result<BakedMaps> exportBakedMaps(MaterialRenderer& renderer, int size, const RenderSettings& settings, const std::string& heightPath,
                                  const std::string& normalPath, const ImageWriter& write, Diagnostics& diagnostics) {
    std::optional<BakedMaps> maps = renderer.bake(size, settings, diagnostics);
    if (!maps) {
        // The bake's own error is in diagnostics; this one carries its code.
        ErrorCode code = ErrorCode::Internal;
        for (const Diagnostic& d : diagnostics)
            if (d.severity == Severity::Error) code = d.code;  // the last: the bake's own
        return Diagnostic::error(code, "cannot bake the material");
    }
    if (Status written = write(heightPath, maps->heightPixels()); !written) return std::move(written).error();
    if (!normalPath.empty())
        if (Status written = write(normalPath, maps->normalPixels()); !written) return std::move(written).error();
    return std::move(*maps);
}

}  // namespace relevo
