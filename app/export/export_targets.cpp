// Vulkan GLSL and SPIR-V per program, then SPIRV-Cross's HLSL and MSL of each stage it supports.
#include "app/export/export_targets.h"

#include <nlohmann/json.hpp>

#include "app/export/spirv_compile.h"
#include "app/export/spirv_cross_targets.h"
#include "core/export_layout.h"

namespace relevo {
namespace {

const std::string& stageText(const StageSources& s, SpirvStage stage) {
    switch (stage) {
        case SpirvStage::Vertex: return s.vertex;
        case SpirvStage::TessControl: return s.tessControl;
        case SpirvStage::TessEvaluation: return s.tessEvaluation;
        case SpirvStage::Fragment: return s.fragment;
    }
    return s.fragment;
}

nlohmann::ordered_json layoutJson(const LaidOutProgram& program, const std::vector<SpirvModule>& modules) {
    nlohmann::ordered_json members = nlohmann::ordered_json::array();
    for (const LaidOutUniform& u : program.uniforms) {
        nlohmann::ordered_json m{{"name", u.name}, {"type", u.glslType}, {"offset", u.offset}};
        if (u.arraySize > 0) {
            m["arraySize"] = u.arraySize;
            m["arrayStride"] = u.arrayStride;  // element i of uniforms.json's "name[i]" is at offset + i · arrayStride
        }
        members.push_back(m);
    }
    nlohmann::ordered_json samplers = nlohmann::ordered_json::array();
    for (const LaidOutSampler& s : program.samplers)
        samplers.push_back({{"name", s.name}, {"type", s.glslType}, {"set", kVulkanSamplerSet}, {"binding", s.binding}});
    nlohmann::ordered_json missing = nlohmann::ordered_json::object();
    for (CrossBackend backend : {CrossBackend::Hlsl, CrossBackend::Msl}) {
        nlohmann::ordered_json stages = nlohmann::ordered_json::array();
        for (const SpirvModule& m : modules)
            if (!crossSupports(backend, m.stage)) stages.push_back(spirvStageExtension(m.stage));
        missing[backend == CrossBackend::Hlsl ? "hlsl" : "msl"] = stages;
    }
    return {{"uniformBlock",
             {{"name", kVulkanUniformBlock}, {"set", kVulkanUniformSet}, {"binding", kVulkanUniformBinding}, {"layout", "std140"},
              {"size", program.blockSize}, {"members", members}}},
            {"samplers", samplers},
            {"stagesWithoutTranslation", missing}};
}

}  // namespace

std::optional<ExportTargets> parseExportTargets(std::string_view name) {
    if (name == "gl") return ExportTargets{};
    if (name == "vulkan") return ExportTargets{true, false, false};
    if (name == "hlsl") return ExportTargets{false, true, false};
    if (name == "msl") return ExportTargets{false, false, true};
    if (name == "all") return ExportTargets{true, true, true};
    return std::nullopt;
}

Result<std::vector<ExportedFile>> targetFiles(const ExportTargets& targets, const std::vector<ExportProgram>& programs,
                                              const std::map<std::string, int>& samplerUnits) {
    std::vector<ExportedFile> files;
    if (!targets.vulkan && !targets.hlsl && !targets.msl) return files;
    nlohmann::ordered_json layout;
    layout["format"] = "relevo-vulkan-layout";
    layout["version"] = 1;
    layout["note"] = "Each program's loose uniforms are one std140 uniform block (the same members in every stage: one buffer); "
                     "samplers are combined image samplers in their own set. gl_VertexID and gl_InstanceID became gl_VertexIndex "
                     "and gl_InstanceIndex: draw with firstVertex 0 and firstInstance 0 (u_instanceBase carries the first instance), "
                     "since gl_InstanceIndex counts from firstInstance where gl_InstanceID does not.";
    for (const ExportProgram& program : programs) {
        auto vulkan = layOutProgram(program.stages, LayoutFlavour::Vulkan, samplerUnits);
        if (!vulkan) return std::move(vulkan).error();
        auto modules = compileVulkanSpirv(program.name, vulkan->stages);
        if (!modules) return std::move(modules).error();
        for (const SpirvModule& m : *modules) {
            const std::string base = program.name + "." + std::string(spirvStageExtension(m.stage));
            if (targets.vulkan) {
                files.push_back({"vulkan/" + base, stageText(vulkan->stages, m.stage)});
                files.push_back({"vulkan/" + base + ".spv", spirvBytes(m.words)});
            }
            for (auto [wanted, backend, folder, extension] : {std::tuple{targets.hlsl, CrossBackend::Hlsl, "hlsl/", ".hlsl"},
                                                              std::tuple{targets.msl, CrossBackend::Msl, "msl/", ".metal"}}) {
                if (!wanted || !crossSupports(backend, m.stage)) continue;
                auto source = crossCompile(backend, m, base);
                if (!source) return std::move(source).error();
                files.push_back({folder + base + extension, std::move(*source)});
            }
        }
        layout["programs"][program.name] = layoutJson(*vulkan, *modules);
    }
    if (targets.vulkan) files.push_back({"vulkan/layout.json", layout.dump(2) + "\n"});
    return files;
}

ExportTargetHook exportTargetHook(const ExportTargets& targets) {
    if (!targets.vulkan && !targets.hlsl && !targets.msl) return {};
    return [targets](const std::vector<ExportProgram>& programs, const std::map<std::string, int>& samplerUnits) {
        return targetFiles(targets, programs, samplerUnits);
    };
}

}  // namespace relevo
