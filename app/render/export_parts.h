// The pieces of the shader-set export (app/render/material_export.cpp puts them together): the file
// list, the text clean-up of exported GLSL, uniforms.json, README.md and the all-or-nothing folder.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/render/material_export.h"
#include "core/glsl_generator.h"

namespace relevo::export_detail {

// The programs an export holds: adding one is one entry here and its draw recipe in drawRecipe
// (export_manifest.cpp).
struct ExportedProgram {
    ProgramKind kind;
    const char* name;  // the files' stem: name.vert, name.tesc, …
};
inline constexpr ExportedProgram kExportedPrograms[] = {
    {ProgramKind::Tessellated, "tessellated"},
    {ProgramKind::Pom, "pom"},
    {ProgramKind::Bake, "bake"},
    {ProgramKind::Mesh, "mesh"},
};

// One file of the export, by its path inside the folder ("images/x.png" makes the folder): its
// contents, or (for the baked maps) a writer that writes it at the given path.
struct ExportFile {
    std::string name;
    std::string contents;
    std::function<Status(const std::string& path)> write;
};

// An exported stage: the assembled text without Relevo's comments (they cite its own sources), with
// header as a comment after the #version line, and the #line markers only when lineDirectives.
std::string exportedStageText(const std::string& assembled, const std::string& header, bool lineDirectives);

// One stage of a program: its GL name, file extension and text.
struct ExportedStage {
    const char* glName;  // GL_VERTEX_SHADER, …
    const char* extension;
    const std::string* text;
};
std::vector<ExportedStage> stagesOf(const StageSources& stages);

// An image the graph reads, as the export copies it.
struct ExportedImage {
    const SamplerBinding* sampler;
    std::string file;  // "images/<name>"
    ImageHeader header;
    int channel = 0;             // the node's channel parameter
    std::array<double, 2> tiling{1.0, 1.0};
};

// What uniforms.json is made from.
struct ManifestInputs {
    const Graph& graph;
    const MaterialGlsl& material;
    const ExportInputs& inputs;
    const std::vector<ExportedImage>& images;
    const std::vector<std::pair<std::string, std::vector<std::string>>>& programFiles;  // program → its stage files
    std::vector<std::string> materialUniforms;  // the uniforms material.glsl declares
};
nlohmann::ordered_json exportManifest(const ManifestInputs& in);

// README.md, from the manifest (so the two never disagree).
std::string exportReadme(const nlohmann::ordered_json& manifest);

// Writes files into a fresh folder beside dir and renames it into place only when complete; dir may
// only hold an earlier export (files named like an export's), which is replaced.
Status writeExportAllOrNothing(const std::string& dir, const std::vector<ExportFile>& files);

}  // namespace relevo::export_detail
