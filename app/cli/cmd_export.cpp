// relevo export PRESET -o DIR: the standalone shader set and a JSON list of its uniforms, for other engines.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/preset_io.h"
#include "app/cli/render_options.h"
#include "app/render/camera.h"
#include "core/atomic_file.h"
#include "core/glsl_generator.h"
#include "core/render_settings.h"

namespace relevo::cli {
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

std::vector<double> matrixValues(const glm::mat4& m) {
    std::vector<double> v;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) v.push_back(m[c][r]);
    return v;
}

}  // namespace

int runExport(const std::vector<std::string>& argv) {
    auto flags = renderValueFlags();
    flags.insert("-o");
    Args args(argv, flags, renderSwitches());
    const std::string path = args.positional(0, "PRESET");
    args.expectPositionals(1);
    const auto dir = args.value("-o");
    if (!dir) throw UsageError{"missing -o DIR"};
    auto preset = loadValidPreset(path);
    if (!preset) return kBadInput;
    const RenderSettings settings = renderSettingsFrom(args, preset->graph.settings);
    const ValidatedGraph validated = validate(preset->graph);
    const MaterialGlsl material = generateMaterial(preset->graph, validated);
    std::string error;
    auto tess = assembleProgram(ProgramKind::Tessellated, material, settings.spacing, error);
    auto pom = tess ? assembleProgram(ProgramKind::Pom, material, settings.spacing, error) : std::nullopt;
    auto bake = pom ? assembleProgram(ProgramKind::Bake, material, settings.spacing, error) : std::nullopt;
    if (!bake) {
        std::cerr << "relevo export: " << error << "\n";
        return kBadInput;
    }
    const std::vector<ExportFile> files{
        {"tessellated.vert", &tess->stages.vertex},        {"tessellated.tesc", &tess->stages.tessControl},
        {"tessellated.tese", &tess->stages.tessEvaluation}, {"tessellated.frag", &tess->stages.fragment},
        {"pom.vert", &pom->stages.vertex},                 {"pom.tesc", &pom->stages.tessControl},
        {"pom.tese", &pom->stages.tessEvaluation},         {"pom.frag", &pom->stages.fragment},
        {"bake.vert", &bake->stages.vertex},               {"bake.frag", &bake->stages.fragment},
    };

    // Every uniform with the value Relevo draws with; matrices for the default framed camera.
    const OrbitCamera camera = cameraFrom(args, settings);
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
    doc["source"] = std::filesystem::path(path).filename().string();
    doc["programs"] = {{"tessellated", {"tessellated.vert", "tessellated.tesc", "tessellated.tese", "tessellated.frag"}},
                       {"pom", {"pom.vert", "pom.tesc", "pom.tese", "pom.frag"}},
                       {"bake", {"bake.vert", "bake.frag"}}};
    doc["draw"] = {{"primitive", "GL_PATCHES"}, {"patchVertices", 4}, {"vertices", 4}, {"instances", settings.instanceCount}};
    doc["material"] = uniformsJson(materialUniforms(preset->graph, material));
    nlohmann::ordered_json samplers = nlohmann::ordered_json::array();
    for (const SamplerBinding& s : material.samplers)
        samplers.push_back({{"name", s.name}, {"node", s.node}, {"image", s.path}, {"unit", kFirstImageUnit + s.unit}});
    doc["images"] = samplers;
    doc["tessellated"] = uniformsJson(templateUniforms(ProgramKind::Tessellated, settings));
    doc["pom"] = uniformsJson(templateUniforms(ProgramKind::Pom, settings));
    doc["frame"] = uniformsJson(frame);
    const std::string uniforms = doc.dump(2) + "\n";

    std::error_code ec;
    std::filesystem::create_directories(*dir, ec);
    if (ec) {
        std::cerr << "relevo export: cannot create '" << *dir << "': " << ec.message() << "\n";
        return kBadInput;
    }
    for (const ExportFile& f : files)
        if (!writeFileAtomically((std::filesystem::path(*dir) / f.name).string(), *f.text, error)) {
            std::cerr << error << "\n";
            return kBadInput;
        }
    if (!writeFileAtomically((std::filesystem::path(*dir) / "uniforms.json").string(), uniforms, error)) {
        std::cerr << error << "\n";
        return kBadInput;
    }
    std::cout << *dir << "\n";
    return kOk;
}

}  // namespace relevo::cli
