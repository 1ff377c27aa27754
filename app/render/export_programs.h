// The shader files of `relevo export`: each program's stages with the OpenGL layouts of
// core/export_layout.h (so they pass glslangValidator -G), plus the files of further targets
// (Vulkan SPIR-V, HLSL, MSL), which a hook from outside this library makes: relevo_render travels
// to render-only machines without glslang or SPIRV-Cross (app/export/export_targets.h has the hook).
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/glsl_generator.h"
#include "core/result.h"

namespace relevo {

// One file of an export: its path relative to the export folder (may hold one subfolder: "vulkan/…").
struct ExportedFile {
    std::string path;
    std::string bytes;
};

// A program as exported: "tessellated", "pom" or "bake", with its assembled stages.
struct ExportProgram {
    std::string name;
    StageSources stages;
};

// Makes the further targets' files from the programs (as assembled, without layouts) and the units
// the samplers are bound to. Empty: the OpenGL files only.
using ExportTargetHook = std::function<Result<std::vector<ExportedFile>>(const std::vector<ExportProgram>&, const std::map<std::string, int>& samplerUnits)>;

// The subfolders further targets write to ("vulkan", "hlsl", "msl"), and whether a path relative to
// the export folder is a file such a target writes there (a plain name ending in .spv, a stage's
// extension, .hlsl, .metal or .json): what an earlier export may hold and a new one may replace.
bool isExportTargetFolder(const std::string& name);
bool isExportTargetFile(const std::string& relativePath);

// The texture unit of every sampler the programs may declare: the templates' (core/render_settings.h)
// and the material's images (kFirstImageUnit + their unit).
std::map<std::string, int> exportSamplerUnits(const MaterialGlsl& material);

}  // namespace relevo
