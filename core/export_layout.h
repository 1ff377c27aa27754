// Explicit layouts for the exported programs, so that tools other than an OpenGL driver accept
// them: glslangValidator -G (SPIR-V for OpenGL) and -V (Vulkan), and SPIRV-Cross after that.
// Pure text processing over assembled stages (no pragmas left), no GL.
//
// OpenGL flavour:
//  - every global non-opaque `uniform T name;` gets layout(location = L): one assignment for the
//    whole program, by name in byte order (a name in two stages gets one location), each taking as
//    many locations as a vertex attribute of its type would (mat4 4, mat3 3, arrays N × element;
//    OpenGL itself needs only one per matrix, so this leaves gaps, never overlaps);
//  - samplers get layout(binding = unit): the unit samplerUnits names, else the lowest free one;
//  - stage inputs and outputs get layout(location = K), assigned per interface (vertex → tess
//    control → tess evaluation → fragment, or vertex → fragment) by name, the same K on both
//    sides; `patch` variables after the per-vertex ones; fragment output location 0.
//  Layouts already present are kept and merged with (binding = 33 stays; location = 2 is honoured).
//
// Vulkan flavour: the same, except that loose uniforms are not allowed there, so every stage gets
//    layout(std140, set = 0, binding = 0) uniform RelevoUniforms { ... };
// with the SAME members in every stage of the program (one buffer for the host), largest alignment
// first then by name, std140 offsets in LaidOutUniform::offset; samplers take set 1 and
// binding = their OpenGL unit; gl_VertexID → gl_VertexIndex and gl_InstanceID → gl_InstanceIndex.
// Vulkan's gl_VertexIndex includes firstVertex like OpenGL's gl_VertexID includes `first`, but
// gl_InstanceIndex includes firstInstance where gl_InstanceID does not: draw with firstInstance 0
// (Relevo's programs carry their first instance in u_instanceBase instead).
//
// Anything the pass cannot handle (interface blocks, initialised uniforms in the Vulkan flavour,
// array sizes that are not literals, two types for one name) fails with ErrorCode::Internal.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/glsl_generator.h"
#include "core/result.h"

namespace relevo {

enum class LayoutFlavour { OpenGl, Vulkan };

inline constexpr int kVulkanUniformSet = 0;
inline constexpr int kVulkanUniformBinding = 0;
inline constexpr int kVulkanSamplerSet = 1;
inline constexpr const char* kVulkanUniformBlock = "RelevoUniforms";

struct LaidOutUniform {
    std::string name, glslType;
    int arraySize = 0;   // 0: not an array
    int location = -1;   // OpenGL flavour
    int offset = -1;     // Vulkan flavour: std140 offset in RelevoUniforms
    int arrayStride = 0; // Vulkan flavour, arrays: bytes from one element to the next (std140 pads to 16)
};

struct LaidOutSampler {
    std::string name, glslType;
    int binding = 0;  // the texture unit (OpenGL) or binding in set kVulkanSamplerSet (Vulkan)
};

struct LaidOutProgram {
    StageSources stages;
    std::vector<LaidOutUniform> uniforms;  // by location (OpenGL) or in block order (Vulkan)
    std::vector<LaidOutSampler> samplers;  // by binding
    int blockSize = 0;                     // Vulkan: RelevoUniforms' std140 size in bytes
};

// samplerUnits: the unit each sampler name is bound to (the renderer's). Deterministic.
Result<LaidOutProgram> layOutProgram(const StageSources& stages, LayoutFlavour flavour, const std::map<std::string, int>& samplerUnits);

// Locations a stage variable of this type takes (mat4: 4, dvec4: 2), or 0 for a type the pass does
// not know (structs, opaque types).
int locationsOf(const std::string& glslType);

}  // namespace relevo
