// SPIR-V → HLSL and Metal Shading Language through SPIRV-Cross's C API (Debian's
// libspirv-cross-c-shared-dev, SPIRV-Cross 2021.01.15 / Vulkan SDK 1.3.239).
//
// Which stages each backend takes (tried on every exported program; see docs/EXPORT.md, "Targets"):
//   stage                    HLSL (shader model 5.0)            MSL (2.1, macOS)
//   vertex                   yes                                yes
//   tessellation control     no: no hull shaders; it throws     yes: a compute kernel writing the
//                            "Unsupported builtin in HLSL: 8"   tessellation factors and patch data
//                            (the invocation-id built-in)       to buffers (Metal's model)
//   tessellation evaluation  no: no domain shaders; it throws   yes: a [[patch(quad, N)]] post-
//                            "... 13" (the tess-coord built-in) tessellation vertex function
//   fragment                 yes                                yes
#pragma once
#include <string>

#include "app/export/spirv_compile.h"
#include "core/result.h"

namespace relevo {

enum class CrossBackend { Hlsl, Msl };

// Whether SPIRV-Cross translates this stage for the backend (the table above).
bool crossSupports(CrossBackend backend, SpirvStage stage);

// The stage's source for the backend; it also tries the stages the table says no to (tests check
// the table that way). Fails (ErrorCode::Shader) with SPIRV-Cross's message, naming
// `what` (e.g. "pom.frag").
Result<std::string> crossCompile(CrossBackend backend, const SpirvModule& module, const std::string& what);

}  // namespace relevo
