// glslang: one process-wide initialisation, then a TShader per stage and a TProgram that links them.
#include "app/export/spirv_compile.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <memory>
#include <mutex>

namespace relevo {
namespace {

EShLanguage language(SpirvStage stage) {
    switch (stage) {
        case SpirvStage::Vertex: return EShLangVertex;
        case SpirvStage::TessControl: return EShLangTessControl;
        case SpirvStage::TessEvaluation: return EShLangTessEvaluation;
        case SpirvStage::Fragment: return EShLangFragment;
    }
    return EShLangVertex;
}

void initialiseGlslang() {
    // glslang keeps process-wide tables; they live until the process ends (FinalizeProcess is never
    // needed by a command that exits).
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

}  // namespace

std::string_view spirvStageExtension(SpirvStage stage) {
    switch (stage) {
        case SpirvStage::Vertex: return "vert";
        case SpirvStage::TessControl: return "tesc";
        case SpirvStage::TessEvaluation: return "tese";
        case SpirvStage::Fragment: return "frag";
    }
    return "?";
}

Result<std::vector<SpirvModule>> compileVulkanSpirv(const std::string& programName, const StageSources& stages) {
    initialiseGlslang();
    const std::pair<SpirvStage, const std::string*> present[] = {{SpirvStage::Vertex, &stages.vertex},
                                                                 {SpirvStage::TessControl, &stages.tessControl},
                                                                 {SpirvStage::TessEvaluation, &stages.tessEvaluation},
                                                                 {SpirvStage::Fragment, &stages.fragment}};
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    std::vector<std::unique_ptr<glslang::TShader>> shaders;  // outlive the program that links them
    glslang::TProgram program;
    std::vector<SpirvStage> order;
    for (const auto& [stage, text] : present) {
        if (text->empty()) continue;
        auto shader = std::make_unique<glslang::TShader>(language(stage));
        const char* source = text->c_str();
        const std::string name = programName + "." + std::string(spirvStageExtension(stage));
        const char* names[] = {name.c_str()};
        shader->setStringsWithLengthsAndNames(&source, nullptr, names, 1);
        shader->setEnvInput(glslang::EShSourceGlsl, language(stage), glslang::EShClientVulkan, 100);
        shader->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
        shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
        if (!shader->parse(GetDefaultResources(), 450, false, messages))
            return Diagnostic::error(ErrorCode::Shader, "the Vulkan " + name + " does not compile (glslang):\n" + shader->getInfoLog());
        program.addShader(shader.get());
        shaders.push_back(std::move(shader));
        order.push_back(stage);
    }
    if (!program.link(messages))
        return Diagnostic::error(ErrorCode::Shader, "the Vulkan " + programName + " program does not link (glslang):\n" + program.getInfoLog());
    std::vector<SpirvModule> modules;
    for (SpirvStage stage : order) {
        SpirvModule module{stage, {}};
        spv::SpvBuildLogger logger;
        glslang::SpvOptions options;
        glslang::GlslangToSpv(*program.getIntermediate(language(stage)), module.words, &logger, &options);
        if (module.words.empty())
            return Diagnostic::error(ErrorCode::Shader, "glslang made no SPIR-V for " + programName + "." + std::string(spirvStageExtension(stage)) +
                                                            ":\n" + logger.getAllMessages());
        modules.push_back(std::move(module));
    }
    return modules;
}

std::string spirvBytes(const std::vector<std::uint32_t>& words) {
    std::string bytes;
    bytes.reserve(words.size() * 4);
    for (std::uint32_t w : words)
        for (int shift = 0; shift < 32; shift += 8) bytes += static_cast<char>(w >> shift & 0xffu);
    return bytes;
}

}  // namespace relevo
