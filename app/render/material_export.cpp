// The shader-set export and the baked-map export shared by relevo export / relevo bake and the editor.
#include "app/render/material_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "app/render/export_parts.h"
#include "app/render/export_programs.h"
#include "core/atomic_file.h"
#include "core/export_layout.h"
#include "core/glsl_generator.h"
#include "core/limits.h"
#include "core/mesh_vertex.h"
#include "core/shader_library.h"
#include "core/surface.h"
#include "core/validate.h"

namespace relevo {
namespace {

using namespace export_detail;
namespace fs = std::filesystem;

// The header comment of an exported stage or of material.glsl.
std::string stageHeader(const std::string& sourceName, const std::string& what) {
    return "// " + what + " of the material " + sourceName + ", exported by Relevo.\n"
           "// Uniforms, textures and the draw: uniforms.json and README.md beside this file.\n";
}

std::string libraryHeader(const std::string& sourceName, const MaterialGlsl& material, const Graph& graph) {
    // The signatures and what they mean: a comment-only text in shaders/export/, beside the GLSL it describes.
    std::string h = "// material.glsl: the functions of the material " + sourceName + ", exported by Relevo, for your own\n" +
                    shaderFile("export/material_library_header.glsl").value_or("");
    const std::vector<UniformValue> uniforms = materialUniforms(graph, material);
    if (uniforms.empty()) h += "//   none\n";
    for (const UniformValue& u : uniforms) h += "//   " + u.glslType + " " + u.name + "\n";
    h += "// Noise: a const-array permutation table, so it needs no texture binding (the programs beside it\n"
         "// read the same values from the noise table texture, which is faster).\n";
    return h;
}

// The image nodes' files, each copied once as images/<file name> (with the node id in front where two
// different files share a name).
Result<std::vector<ExportedImage>> exportedImages(const Graph& graph, const MaterialGlsl& material, const ExportInputs& in,
                                                  std::vector<ExportFile>& files) {
    std::vector<ExportedImage> images;
    std::map<std::string, std::string> fileOfPath;  // resolved path → file in the export
    std::set<std::string> taken;
    for (const SamplerBinding& s : material.samplers) {
        const fs::path resolved = fs::path(s.path).is_absolute() ? fs::path(s.path) : fs::path(in.baseDir) / s.path;
        ExportedImage image{&s, {}, {}, 0, {1.0, 1.0}};
        if (const Node* node = graph.findNode(s.node)) {
            image.channel = graph.param(*node, "channel").asInt();
            const ParamValue tiling = graph.param(*node, "tiling");
            image.tiling = {tiling.number[0], tiling.number[1]};
        }
        if (in.images) {
            auto header = in.images->inspect(resolved.string());
            if (!header) return std::move(header).error();
            image.header = *header;
        }
        auto known = fileOfPath.find(resolved.string());
        if (known != fileOfPath.end()) {
            image.file = known->second;
        } else {
            Result<std::string> bytes = readFile(resolved.string(), limits::kMaterialImageBytes);
            if (!bytes) return std::move(bytes).error();
            std::string name = resolved.filename().string();
            if (!taken.insert(name).second) taken.insert(name = "n" + std::to_string(s.node) + "_" + name);
            image.file = "images/" + name;
            fileOfPath[resolved.string()] = image.file;
            files.push_back({image.file, std::move(*bytes), {}});
        }
        images.push_back(std::move(image));
    }
    return images;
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

ExportMesh exportMeshOf(const TriangleMesh& mesh, const RenderSettings& settings, const DisplacementBounds& bounds) {
    RenderSettings framed = settings;
    applyDisplacementBounds(framed, bounds);
    return {&mesh, fs::path(mesh.source).filename().string(), bounds, defaultExportCamera(framed, true)};
}

Status exportShaderSet(const Graph& graph, const ExportInputs& inputs, const std::string& dir) {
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
    std::vector<ExportFile> files;
    std::vector<std::pair<std::string, std::vector<std::string>>> programFiles;
    std::vector<ExportProgram> forTargets;  // without Relevo's comments, for the further targets
    const std::map<std::string, int> samplerUnits = exportSamplerUnits(material);
    for (const ExportedProgram& program : kExportedPrograms) {
        const RenderSettings drawn = program.kind == ProgramKind::Mesh ? meshDrawSettings(inputs.settings) : inputs.settings;
        auto assembled = assembleProgram(program.kind, material, programVariant(drawn));
        if (!assembled) return std::move(assembled).error();
        // Explicit OpenGL layouts (core/export_layout.h), so every stage passes glslangValidator -G.
        auto laidOut = layOutProgram(assembled->stages, LayoutFlavour::OpenGl, samplerUnits);
        if (!laidOut) return std::move(laidOut).error();
        std::vector<std::string> names;
        for (const ExportedStage& stage : stagesOf(laidOut->stages)) {
            const std::string name = std::string(program.name) + stage.extension;
            const std::string header = stageHeader(inputs.sourceName, std::string("The ") + stage.glName + " of the " + program.name + " program");
            files.push_back({name, exportedStageText(*stage.text, header, inputs.lineDirectives), {}});
            names.push_back(name);
        }
        StageSources clean = assembled->stages;
        for (std::string* text : {&clean.vertex, &clean.tessControl, &clean.tessEvaluation, &clean.fragment, &clean.compute})
            if (!text->empty()) *text = exportedStageText(*text, "", false);
        forTargets.push_back({program.name, std::move(clean)});
        programFiles.emplace_back(program.name, std::move(names));
    }
    if (inputs.targets) {  // Vulkan SPIR-V, HLSL, MSL (app/export/export_targets.h)
        auto more = inputs.targets(forTargets, samplerUnits);
        if (!more) return std::move(more).error();
        for (ExportedFile& f : *more) files.push_back({f.path, std::move(f.bytes), {}});
    }
    auto library = assembleMaterialLibrary(material, NoiseLookup::ConstArray);
    if (!library) return std::move(library).error();
    files.push_back({"material.glsl", libraryHeader(inputs.sourceName, material, graph) + exportedStageText(*library, "", inputs.lineDirectives), {}});

    if (inputs.maps && inputs.writeMap) {
        const BakedMaps* maps = inputs.maps;
        const MapWriter& write = inputs.writeMap;
        files.push_back({"height.exr", {}, [maps, &write](const std::string& p) { return write(p, maps->heightPixels(), 32); }});
        files.push_back({"height.png", {}, [maps, &write](const std::string& p) { return write(p, maps->heightPixels(), 16); }});
        files.push_back({"normal.exr", {}, [maps, &write](const std::string& p) { return write(p, maps->normalPixels(), 32); }});
        files.push_back({"normal.png", {}, [maps, &write](const std::string& p) { return write(p, maps->normalPixels(), 16); }});
    }
    if (inputs.mesh.mesh) files.push_back({"mesh.bin", meshBinary(*inputs.mesh.mesh), {}});
    auto images = exportedImages(graph, material, inputs, files);
    if (!images) return std::move(images).error();

    ExportInputs withMaps = inputs;
    if (!inputs.writeMap) withMaps.maps = nullptr;
    const ManifestInputs manifestInputs{graph, material, withMaps, *images, programFiles, {}};
    const nlohmann::ordered_json manifest = exportManifest(manifestInputs);
    files.push_back({"uniforms.json", manifest.dump(2) + "\n", {}});
    files.push_back({"README.md", exportReadme(manifest), {}});
    return writeExportAllOrNothing(dir, files);  // its error names a file or folder
}

Result<BakedMaps> bakeForExport(MaterialRenderer& renderer, int size, const RenderSettings& settings, Diagnostics& diagnostics) {
    std::optional<BakedMaps> maps = renderer.bake(size, settings, diagnostics);
    if (!maps) {
        // The bake's own error is in diagnostics; this one carries its code.
        ErrorCode code = ErrorCode::Internal;
        for (const Diagnostic& d : diagnostics)
            if (d.severity == Severity::Error) code = d.code;  // the last: the bake's own
        return Diagnostic::error(code, "cannot bake the material");
    }
    return std::move(*maps);
}

Result<BakedMaps> exportBakedMaps(MaterialRenderer& renderer, int size, const RenderSettings& settings, const std::string& heightPath,
                                  const std::string& normalPath, const ImageWriter& write, Diagnostics& diagnostics) {
    Result<BakedMaps> maps = bakeForExport(renderer, size, settings, diagnostics);
    if (!maps) return maps;
    if (Status written = write(heightPath, maps->heightPixels()); !written) return std::move(written).error();
    if (!normalPath.empty())
        if (Status written = write(normalPath, maps->normalPixels()); !written) return std::move(written).error();
    return maps;
}

}  // namespace relevo
