// GLSL → SPIR-V through the glslang library (Debian's glslang-dev), for the Vulkan flavour of an
// exported program (core/export_layout.h): all stages parsed and linked as one program, so the
// stage interfaces are checked as glslangValidator -V -l checks them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/glsl_generator.h"
#include "core/result.h"

namespace relevo {

enum class SpirvStage { Vertex, TessControl, TessEvaluation, Fragment };
std::string_view spirvStageExtension(SpirvStage stage);  // "vert", "tesc", "tese", "frag"

struct SpirvModule {
    SpirvStage stage;
    std::vector<std::uint32_t> words;
};

// Vulkan 1.0 / SPIR-V 1.0 modules of every present stage (compute is not exported), in pipeline
// order. Fails (ErrorCode::Shader) with glslang's log, naming the program.
Result<std::vector<SpirvModule>> compileVulkanSpirv(const std::string& programName, const StageSources& vulkanStages);

// The module's words as little-endian bytes: what a .spv file holds.
std::string spirvBytes(const std::vector<std::uint32_t>& words);

}  // namespace relevo
