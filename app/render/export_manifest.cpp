// uniforms.json: every uniform of every exported program with its GLSL type and the value Relevo
// draws with (as the JSON type that fits it), the material's parameters with their nodes and ranges,
// the uniforms the host sets itself and their conventions, the textures to bind, and each program's draw.
#include <cmath>

#include "app/render/export_parts.h"
#include "app/render/noise_tables.h"
#include "core/mesh_vertex.h"
#include "core/node_def.h"
#include "core/patch_grid.h"

namespace relevo::export_detail {
namespace {

using Json = nlohmann::ordered_json;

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

bool isIntType(const std::string& type) { return type == "int" || type.rfind("ivec", 0) == 0 || type.find("sampler") != std::string::npos; }
bool isBoolType(const std::string& type) { return type == "bool" || type.rfind("bvec", 0) == 0; }

// A value as the JSON type of its GLSL type: int (and samplers: the unit) as integers, bool as
// bools, floats as numbers; one component alone, vectors and matrices (flat, column-major) as arrays.
Json valueJson(const std::string& type, const std::vector<double>& value) {
    auto component = [&](double v) -> Json {
        if (isIntType(type)) return static_cast<long long>(std::llround(v));
        if (isBoolType(type)) return v != 0.0;
        return v;  // the host's float conversion gives what Relevo's glUniform*f receives
    };
    if (value.size() == 1) return component(value[0]);
    Json list = Json::array();
    for (double v : value) list.push_back(component(v));
    return list;
}

std::vector<double> matrixValues(const glm::mat4& m) {
    std::vector<double> v;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) v.push_back(m[c][r]);
    return v;
}

// The uniforms the host sets itself, with the values that reproduce `relevo render` at the export's size.
struct HostUniform {
    UniformValue value;
    const char* meaning;
};

std::vector<HostUniform> hostUniforms(const ExportInputs& in, const OrbitCamera& camera, const std::array<int, 2>& grid) {
    const double aspect = double(in.size[0]) / double(in.size[1]);
    const glm::vec3 eye = camera.eye();
    return {
        {{"u_model", "mat4", matrixValues(glm::mat4(1.0f))}, "object space to world space (identity: the surface at the origin)"},
        {{"u_modelInverse", "mat4", matrixValues(glm::mat4(1.0f))}, "the inverse of u_model: world to object space (POM marches in object space)"},
        {{"u_normalMatrix", "mat3", {1, 0, 0, 0, 1, 0, 0, 0, 1}}, "the inverse transpose of u_model's upper 3x3"},
        {{"u_viewProjection", "mat4", matrixValues(camera.viewProjection(aspect))},
         "projection * view: world space to GL clip space (z in [-w, w]); perspective with the aspect size[0] / size[1]"},
        {{"u_cameraWorld", "vec3", {eye.x, eye.y, eye.z}}, "the eye position in world space"},
        {{"u_viewportSize", "vec2", {double(in.size[0]), double(in.size[1])}}, "the viewport in pixels (glViewport's width and height)"},
        {{"u_patchCount", "ivec2", {double(grid[0]), double(grid[1])}},
         "the patch grid of this draw (U x V patches); the draw has 4 * U * V vertices. Its value here is the one Relevo "
         "sizes for this camera and viewport; a host may keep it for any view (more patches only cost time)"},
        {{"u_instanceBase", "int", {0}}, "the first instance of this draw (0 when one draw draws them all)"},
        {{"u_maxTessLevel", "float", {double(in.maxTessLevel)}}, "GL_MAX_TESS_GEN_LEVEL of the host's context (the value is the exporter's)"},
    };
}

bool isHostUniform(const std::string& name, const std::vector<HostUniform>& host) {
    for (const HostUniform& h : host)
        if (h.value.name == name) return true;
    return false;
}

// The material parameters: each uniform with the node and parameter it carries, labelled for a UI.
Json parametersJson(const Graph& graph, const MaterialGlsl& material) {
    Json list = Json::array();
    for (const UniformBinding& b : material.uniforms) {
        const Node* node = graph.findNode(b.node);
        const NodeDef* def = node ? findNodeDef(node->type) : nullptr;
        if (!node || !def) continue;
        const int index = def->paramIndex(b.param);
        if (index < 0) continue;
        const ParamDef& param = def->params[static_cast<std::size_t>(index)];
        const ParamValue value = graph.param(*node, b.param);
        const int n = componentCount(b.type);
        std::vector<double> current(value.number.begin(), value.number.begin() + n);
        std::vector<double> fallback(param.defaultValue.number.begin(), param.defaultValue.number.begin() + n);
        double lo = param.min, hi = param.max;
        std::string label = def->title + ": " + param.name;
        // An exposed parameter node: its own name and range are what the author set, and its value in
        // the preset is its default (the node type's default may lie outside that range).
        if (node->type == "parameter") {
            const std::string name = graph.param(*node, "name").text;
            if (b.param == "value") {
                label = name;
                lo = graph.param(*node, "min").number[0];
                hi = graph.param(*node, "max").number[0];
                fallback = current;
            } else {
                label = name + " (" + b.param + ")";
            }
        }
        Json entry;
        entry["uniform"] = b.name;
        entry["type"] = b.glslType;
        entry["node"] = b.node;
        entry["nodeType"] = node->type;
        entry["nodeTitle"] = def->title;
        entry["parameter"] = b.param;
        entry["label"] = label;
        entry["value"] = valueJson(b.glslType, current);
        entry["min"] = valueJson(b.glslType, {lo});
        entry["max"] = valueJson(b.glslType, {hi});
        entry["default"] = valueJson(b.glslType, fallback);
        if (!param.enumNames.empty()) entry["choices"] = param.enumNames;
        if (!param.description.empty()) entry["description"] = param.description;
        list.push_back(entry);
    }
    return list;
}

// A draw with the target and fixed-function state the surface and mesh programs draw with (relevo render's).
Json withSurfaceDrawState(Json draw) {
    draw.update(Json{{"target", "RGBA8 colour with a 24-bit depth buffer, viewport size[0] x size[1]"},
            {"clearColor", {0.09, 0.09, 0.11, 1.0}},
            {"clearDepth", 1.0},
            {"depthTest", "GL_LESS"},
            {"depthWrite", true},
            {"cullFace", false},
            {"blend", false}});
    return draw;
}

// The mesh program's draw: its attributes (core/mesh_vertex.h) and, with an exported mesh, mesh.bin's.
Json meshDrawRecipe(const ExportMesh& mesh) {
    Json attributes = Json::array();
    for (const MeshAttributeLayout& a : kMeshAttributes)
        attributes.push_back({{"location", a.location}, {"name", a.name}, {"type", a.glslType}, {"meaning", a.meaning}});
    const std::string triangles = mesh.mesh ? std::to_string(mesh.mesh->triangleCount()) : "triangles";
    Json draw = {{"vertexInput", {{"attributes", attributes}, {"indices", "GL_UNSIGNED_INT, three per triangle, counter-clockwise seen from outside"}}},
                 {"primitive", "GL_PATCHES"},
                 {"patchVertices", 3},
                 {"call", "glDrawElements(GL_PATCHES, 3 * " + triangles + ", GL_UNSIGNED_INT, 0)"},
                 {"instances", 1}};
    if (mesh.mesh) {
        draw["count"] = 3 * mesh.mesh->triangleCount();
        draw["vertexInput"]["buffer"] = "mesh.bin (see mesh in uniforms.json)";
        draw["note"] = "the uniforms are for mesh.bin's mesh: u_heightBounds are the displacement's bounds over it and the host "
                       "values frame it as relevo render --mesh does. Mesa's llvmpipe (22.3) drops tessellated vertices past about "
                       "65 536 in one draw: there Relevo splits the draw into calls of at most 20 triangles (60 indices) each";
    } else {
        draw["note"] = "u_heightBounds here are the bounds over the parametric surface; for a mesh of about radius 1 about the "
                       "origin they hold as long as the graph reads positions inside the same box; relevo export --mesh FILE "
                       "writes the mesh and the bounds over it";
    }
    return withSurfaceDrawState(draw);
}

// The exported mesh (mesh.bin): the interleaved vertices, then the indices.
Json meshJson(const ExportMesh& mesh) {
    Json attributes = Json::array();
    for (const MeshAttributeLayout& a : kMeshAttributes)
        attributes.push_back({{"location", a.location}, {"name", a.name}, {"components", a.components}, {"type", "GL_FLOAT"},
                              {"offset", a.offset}});
    const std::size_t vertices = mesh.mesh->vertexCount();
    return {{"file", "mesh.bin"},
            {"source", mesh.sourceName},
            {"vertexCount", vertices},
            {"triangleCount", mesh.mesh->triangleCount()},
            {"byteOrder", "little-endian"},
            {"vertexOffset", 0},
            {"vertexStride", sizeof(PackedMeshVertex)},
            {"attributes", attributes},
            {"indexOffset", vertices * sizeof(PackedMeshVertex)},
            {"indexType", "GL_UNSIGNED_INT"},
            {"indexCount", mesh.mesh->indices.size()},
            {"positions", "as Relevo draws the file: centred and fitted to the unit sphere, with computed normals, tangents and "
                          "displacement directions where the file has none"},
            {"camera", {{"azimuthDegrees", mesh.camera.azimuthDegrees}, {"elevationDegrees", mesh.camera.elevationDegrees},
                        {"distance", mesh.camera.distance}, {"note", "the mesh program's host values use this camera"}}}};
}

// One program's draw, as README.md spells it out.
Json drawRecipe(ProgramKind kind, const ExportInputs& in, const std::array<int, 2>& grid) {
    switch (kind) {
        case ProgramKind::Tessellated:
        case ProgramKind::Pom:
            return withSurfaceDrawState({{"vertexInput", "none: bind an empty vertex array object; positions come from gl_VertexID"},
                    {"primitive", "GL_PATCHES"},
                    {"patchVertices", 4},
                    {"call", "glDrawArraysInstanced(GL_PATCHES, 0, " + std::to_string(4 * grid[0] * grid[1]) + ", " +
                                 std::to_string(std::max(in.settings.instanceCount, 1)) + ")"},
                    {"first", 0},
                    {"count", 4 * grid[0] * grid[1]},
                    {"instances", std::max(in.settings.instanceCount, 1)}});
        case ProgramKind::Bake:
            return {{"vertexInput", "none: bind an empty vertex array object; one triangle from gl_VertexID covers the viewport"},
                    {"primitive", "GL_TRIANGLES"},
                    {"call", "glDrawArrays(GL_TRIANGLES, 0, 3)"},
                    {"first", 0},
                    {"count", 3},
                    {"instances", 1},
                    {"target", "a GL_RGBA32F colour attachment of u_bakeSize, viewport the same, no depth buffer"},
                    {"depthTest", false},
                    {"cullFace", false},
                    {"blend", false},
                    {"output", "R: the displacement h; G, B, A: the tangent-space unit normal. Texel (x, y) of the target is "
                               "uv ((x + 0.5) / size, (y + 0.5) / size): use it as a texture without flipping"}};
        case ProgramKind::Mesh: return meshDrawRecipe(in.mesh);
        case ProgramKind::Eval: break;
    }
    return Json::object();
}

Json samplerJson(const std::string& name, const char* type, int unit, const std::string& bind) {
    return {{"name", name}, {"type", type}, {"unit", unit}, {"bind", bind}};
}

// The baked maps: files, formats, sampler state, row order and the packing POM undoes.
Json mapsJson(const ExportInputs& in) {
    if (!in.maps)
        return {{"baked", false},
                {"note", "this export was made without a GPU context, so it has no baked maps: u_heightRange is [0, 0] and the POM "
                         "program draws the base surface. Bake them with the bake program (README.md) or export again with a GPU."}};
    const std::array<double, 2> range{in.maps->hmin, in.maps->hmax};
    const Json sampler = {{"minFilter", "GL_LINEAR"}, {"magFilter", "GL_LINEAR"}, {"mipmaps", false}, {"wrapS", "GL_REPEAT"}, {"wrapT", "GL_REPEAT"}};
    const std::string rows = "the file's first row is v = 1 (the top of the image): upload it as the texture's last row "
                             "(flip the rows), so that texture coordinate (0, 0) is the image's bottom-left";
    return {{"baked", true},
            {"size", {in.maps->size, in.maps->size}},
            {"heightRange", range},
            {"height",
             {{"uniform", "u_heightTexture"},
              {"unit", kHeightTextureUnit},
              {"files", {{{"file", "height.exr"}, {"internalFormat", "GL_R32F"}, {"data", "32-bit float, one channel"}},
                         {{"file", "height.png"}, {"internalFormat", "GL_R16"}, {"data", "16-bit grey, value / 65535"}}}},
              {"packing", "(h - hmin) / (hmax - hmin) with [hmin, hmax] = heightRange = u_heightRange; POM reads "
                          "mix(u_heightRange.x, u_heightRange.y, texture(u_heightTexture, uv).r)"},
              {"rows", rows},
              {"sampler", sampler}}},
            {"normal",
             {{"uniform", "u_normalMap"},
              {"unit", kNormalMapUnit},
              {"files", {{{"file", "normal.exr"}, {"internalFormat", "GL_RGB32F"}, {"data", "32-bit float, three channels"}},
                         {{"file", "normal.png"}, {"internalFormat", "GL_RGB16"}, {"data", "16-bit RGB, value / 65535"}}}},
              {"packing", "the tangent-space unit normal n (x along the surface's du, y along dv, z the normal) as n * 0.5 + 0.5"},
              {"rows", rows},
              {"sampler", sampler}}}};
}

Json imagesJson(const std::vector<ExportedImage>& images) {
    Json list = Json::array();
    static const char* const kInternal[4] = {"GL_R32F", "GL_RG32F", "GL_RGB32F", "GL_RGBA32F"};
    for (const ExportedImage& image : images) {
        const int channels = std::clamp(image.header.channels, 1, 4);
        std::vector<std::string> swizzle;
        for (int c = 0; c < 4; ++c) swizzle.push_back(std::string("GL_") + "RGBA"[std::min(c, channels - 1)]);
        for (std::string& s : swizzle) s = s == "GL_R" ? "GL_RED" : s == "GL_G" ? "GL_GREEN" : s == "GL_B" ? "GL_BLUE" : "GL_ALPHA";
        list.push_back({{"uniform", image.sampler->name},
                        {"unit", kFirstImageUnit + image.sampler->unit},
                        {"node", image.sampler->node},
                        {"file", image.file},
                        {"presetPath", image.sampler->path},
                        {"size", {image.header.width, image.header.height}},
                        {"channels", channels},
                        {"internalFormat", kInternal[channels - 1]},
                        {"decode", "every channel as float: an integer format's value / (2^bits - 1), no sRGB decoding, "
                                   "non-finite values (float formats) as 0"},
                        {"swizzle", swizzle},
                        {"rows", "the file's first row is v = 1 (the top of the image): upload it as the texture's last row"},
                        {"sampler", {{"minFilter", "GL_LINEAR"}, {"magFilter", "GL_LINEAR"}, {"mipmaps", false}, {"wrapS", "GL_REPEAT"}, {"wrapT", "GL_REPEAT"}}},
                        {"channelRead", image.channel},
                        {"tiling", image.tiling},
                        {"note", "the node reads component channelRead of texture(sampler, uv * tiling)"}});
    }
    return list;
}

Json noiseTableJson() {
    static_assert(kDefaultNoiseLookup == NoiseLookup::Texture2D, "export the table the default noise lookup reads");
    return {{"name", "relevo_noiseTable"},
            {"type", "usampler2D"},
            {"unit", kNoiseTableUnit},
            {"target", "GL_TEXTURE_2D"},
            {"internalFormat", "GL_RGBA8UI"},
            {"size", {kNoiseTableWidth, kNoiseTableHeight}},
            {"upload", "glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 256, 257, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, the bytes of data)"},
            {"sampler", {{"minFilter", "GL_NEAREST"}, {"magFilter", "GL_NEAREST"}, {"mipmaps", false}}},
            {"note", "Perlin's permutation tables for the noise functions: data is base64 of 256 x 257 RGBA8 texels, row 0 first "
                     "(rows 0-255 at (X, Y): P[P[X]+Y], P[P[X]+Y+1], P[P[X+1]+Y], P[P[X+1]+Y+1]; row 256 at i: P[i], P[i+1], 0, 0; "
                     "indices mod 256). The programs declare layout(binding = unit): bind the texture to that unit; no uniform to set."},
            {"data", base64(noiseTableTexels())}};
}

}  // namespace

Json exportManifest(const ManifestInputs& in) {
    const ExportInputs& x = in.inputs;
    RenderSettings s = x.settings;
    s.maxTessLevel = x.maxTessLevel;
    const double aspect = double(x.size[0]) / double(x.size[1]);
    const std::array<int, 2> grid =
        drawPatchGrid(s, {x.camera.eye(), 0.5 * x.size[1] * x.camera.projection(aspect)[1][1], x.maxTessLevel});
    const std::vector<HostUniform> host = hostUniforms(x, x.camera, grid);
    // The mesh program's own: the bounds over the exported mesh and a camera that frames it.
    RenderSettings meshSettings = meshDrawSettings(s);
    if (x.mesh.mesh) applyDisplacementBounds(meshSettings, x.mesh.bounds);
    const std::vector<HostUniform> meshHost = x.mesh.mesh ? hostUniforms(x, x.mesh.camera, grid) : host;
    const std::vector<UniformValue> material = materialUniforms(in.graph, in.material);

    Json doc;
    doc["format"] = "relevo-shader-export";
    doc["version"] = 2;
    doc["source"] = x.sourceName;
    doc["size"] = x.size;
    doc["conventions"] = {
        {"values", "each uniform's value has the JSON type of its GLSL type: float as a number (glUniform1f), int as an integer "
                   "(glUniform1i), bool as true/false, vecN/ivecN as an array of N, a sampler as its texture unit (an integer)"},
        {"matrices", "flat, column-major: a matN value is N * N numbers, column 0 first, for glUniformMatrixNfv(location, 1, GL_FALSE, value)"},
        {"space", "object space is z-up; the surface is centred at the origin; uv in [0, 1]^2 over the surface"},
        {"clip", "OpenGL clip space (z in [-w, w]), counter-clockwise front faces, the viewport's origin at the bottom-left"},
        {"roles", "a program uniform's role: setting (a constant of the export), parameter (a material parameter, see parameters), "
                  "host (per frame: see host), sampler (its value is the unit; see textures)"}};
    doc["camera"] = {{"azimuthDegrees", x.camera.azimuthDegrees}, {"elevationDegrees", x.camera.elevationDegrees},
                     {"distance", x.camera.distance},             {"fovYDegrees", x.camera.fovYDegrees},
                     {"target", {x.camera.target.x, x.camera.target.y, x.camera.target.z}},
                     {"aspect", aspect},
                     {"near", std::max(x.camera.distance * 0.01, 1e-3)},
                     {"far", x.camera.distance * 10.0 + 10.0},
                     {"note", "eye = target + distance * (cos el cos az, cos el sin az, sin el); looking at target with +z up"}};

    Json programs = Json::array();
    for (const auto& [name, files] : in.programFiles) {
        const ExportedProgram* program = nullptr;
        for (const ExportedProgram& p : kExportedPrograms)
            if (name == p.name) program = &p;
        if (!program) continue;
        const bool meshProgram = program->kind == ProgramKind::Mesh;
        const std::vector<HostUniform>& programHost = meshProgram ? meshHost : host;
        std::vector<UniformValue> own = templateUniforms(program->kind, meshProgram ? meshSettings : s);
        if (program->kind == ProgramKind::Bake) own.push_back({"u_bakeSize", "vec2", {double(x.maps ? x.maps->size : 1024), double(x.maps ? x.maps->size : 1024)}});
        Json uniforms = Json::array();
        auto add = [&](const UniformValue& u, const char* role) {
            uniforms.push_back({{"name", u.name}, {"type", u.glslType}, {"value", valueJson(u.glslType, u.value)}, {"role", role}});
        };
        const bool surfaceProgram = program->kind != ProgramKind::Bake;
        for (const UniformValue& u : own) {
            if (isHostUniform(u.name, programHost)) continue;  // listed below with the host's value
            add(u, u.glslType.find("sampler") != std::string::npos ? "sampler" : "setting");
        }
        for (const UniformValue& u : material) add(u, u.glslType.find("sampler") != std::string::npos ? "sampler" : "parameter");
        if (surfaceProgram)
            for (const HostUniform& h : programHost) add(h.value, "host");
        Json stages = Json::array();
        for (const std::string& f : files) stages.push_back(f);
        programs.push_back({{"name", name}, {"files", stages}, {"draw", drawRecipe(program->kind, x, grid)}, {"uniforms", uniforms}});
    }
    doc["programs"] = programs;
    doc["parameters"] = parametersJson(in.graph, in.material);

    Json hostList = Json::array();
    for (const HostUniform& h : host)
        hostList.push_back({{"name", h.value.name}, {"type", h.value.glslType}, {"value", valueJson(h.value.glslType, h.value.value)}, {"meaning", h.meaning}});
    doc["host"] = {{"note", "the surface programs' per-frame uniforms: the host sets these from its own camera and viewport; the values "
                            "here draw what relevo render draws at this size with this camera (the mesh program's, with a mesh, "
                            "frame the mesh: see its own uniforms)"},
                   {"uniforms", hostList}};

    Json textures = Json::array();
    textures.push_back(samplerJson("u_heightTexture", "sampler2D", kHeightTextureUnit, "the baked height map (maps.height)"));
    textures.push_back(samplerJson("u_normalMap", "sampler2D", kNormalMapUnit, "the baked normal map (maps.normal)"));
    textures.push_back(samplerJson("u_environmentMap", "sampler2D", kEnvironmentMapUnit,
                                   "an equirectangular environment map (RGB float, mipmapped, rows flipped): sampled only where the "
                                   "setting u_environment is 1; this export has it 0, so nothing needs binding"));
    for (const ExportedImage& image : in.images)
        textures.push_back(samplerJson(image.sampler->name, "sampler2D", kFirstImageUnit + image.sampler->unit, "the image " + image.file + " (images)"));
    if (usesNoiseTable(in.material, kDefaultNoiseLookup))
        textures.push_back(samplerJson("relevo_noiseTable", "usampler2D", kNoiseTableUnit, "the noise table (noiseTable), declared with layout(binding)"));
    doc["textures"] = textures;
    doc["maps"] = mapsJson(x);
    if (x.mesh.mesh) doc["mesh"] = meshJson(x.mesh);
    doc["images"] = imagesJson(in.images);
    if (usesNoiseTable(in.material, kDefaultNoiseLookup)) doc["noiseTable"] = noiseTableJson();

    Json libraryUniforms = Json::array();
    for (const UniformValue& u : material)
        libraryUniforms.push_back({{"name", u.name}, {"type", u.glslType}, {"value", valueJson(u.glslType, u.value)}});
    doc["materialLibrary"] = {
        {"file", "material.glsl"},
        {"functions",
         {"float relevo_displacement(vec3 posObject, vec2 uv, vec3 normalObject)",
          "vec3 relevo_displacementJet(mat3 posObject, mat3x2 uv, mat3 normalObject)",
          "vec3 relevo_baseColor(vec3 posObject, vec2 uv, vec3 normalObject)"}},
        {"uniforms", libraryUniforms},
        {"noise", "the const-array permutation: no texture to bind"}};
    return doc;
}

}  // namespace relevo::export_detail
