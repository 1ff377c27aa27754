// The engine targets of `relevo export --target gl|vulkan|hlsl|msl|all`, beside the OpenGL GLSL
// files every export writes (app/render/export_programs.h):
//   vulkan: vulkan/<program>.<stage> (Vulkan GLSL, core/export_layout.h's Vulkan flavour),
//           vulkan/<program>.<stage>.spv (glslang, SPIR-V 1.0 for Vulkan 1.0) and vulkan/layout.json
//           (each program's RelevoUniforms members with their std140 offsets, its samplers' set and binding);
//   hlsl:   hlsl/<program>.<stage>.hlsl (SPIRV-Cross from that SPIR-V, shader model 5.0);
//   msl:    msl/<program>.<stage>.metal (SPIRV-Cross, MSL 2.1).
// Stages SPIRV-Cross cannot translate for a backend (app/export/spirv_cross_targets.h) are left
// out, and layout.json says which. Linked into relevo only: the render-only build has no glslang.
#pragma once
#include <optional>
#include <string_view>
#include <vector>

#include "app/render/export_programs.h"

namespace relevo {

struct ExportTargets {
    bool vulkan = false, hlsl = false, msl = false;  // OpenGL is always written
};

// "gl", "vulkan", "hlsl", "msl" or "all"; nullopt for anything else.
std::optional<ExportTargets> parseExportTargets(std::string_view name);
inline constexpr const char* kExportTargetNames = "gl, vulkan, hlsl, msl or all";

// Every file of the chosen targets for the programs (as assembled, without layouts), all or nothing.
Result<std::vector<ExportedFile>> targetFiles(const ExportTargets& targets, const std::vector<ExportProgram>& programs,
                                              const std::map<std::string, int>& samplerUnits);

// targetFiles as the hook exportShaderSet takes (empty when no target beyond OpenGL is chosen).
ExportTargetHook exportTargetHook(const ExportTargets& targets);

}  // namespace relevo
