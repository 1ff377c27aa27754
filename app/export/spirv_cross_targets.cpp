// SPIRV-Cross's C API: one context per translation, destroyed with everything it allocated.
#include "app/export/spirv_cross_targets.h"

#include <spirv_cross/spirv_cross_c.h>

#include <memory>

namespace relevo {
namespace {

struct ContextDeleter {
    void operator()(spvc_context_s* context) const { spvc_context_destroy(context); }
};

}  // namespace

bool crossSupports(CrossBackend backend, SpirvStage stage) {
    if (backend == CrossBackend::Msl) return true;
    return stage == SpirvStage::Vertex || stage == SpirvStage::Fragment;
}

Result<std::string> crossCompile(CrossBackend backend, const SpirvModule& module, const std::string& what) {
    const std::string target = backend == CrossBackend::Hlsl ? "HLSL" : "MSL";
    spvc_context raw = nullptr;
    if (spvc_context_create(&raw) != SPVC_SUCCESS) return Diagnostic::error(ErrorCode::Internal, "cannot create a SPIRV-Cross context");
    const std::unique_ptr<spvc_context_s, ContextDeleter> context(raw);
    auto failed = [&](const std::string& step) {
        return Diagnostic::error(ErrorCode::Shader, "SPIRV-Cross cannot " + step + " " + what + " for " + target + ": " +
                                                        spvc_context_get_last_error_string(context.get()));
    };
    spvc_parsed_ir ir = nullptr;
    if (spvc_context_parse_spirv(context.get(), module.words.data(), module.words.size(), &ir) != SPVC_SUCCESS) return failed("read");
    spvc_compiler compiler = nullptr;
    if (spvc_context_create_compiler(context.get(), backend == CrossBackend::Hlsl ? SPVC_BACKEND_HLSL : SPVC_BACKEND_MSL, ir,
                                     SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler) != SPVC_SUCCESS)
        return failed("translate");
    spvc_compiler_options options = nullptr;
    if (spvc_compiler_create_compiler_options(compiler, &options) != SPVC_SUCCESS) return failed("configure");
    bool configured = true;
    if (backend == CrossBackend::Hlsl) {
        configured = spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_HLSL_SHADER_MODEL, 50) == SPVC_SUCCESS;
    } else {
        configured = spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_MSL_VERSION, SPVC_MAKE_MSL_VERSION(2, 1, 0)) == SPVC_SUCCESS &&
                     spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_MSL_PLATFORM, SPVC_MSL_PLATFORM_MACOS) == SPVC_SUCCESS;
    }
    if (!configured || spvc_compiler_install_compiler_options(compiler, options) != SPVC_SUCCESS) return failed("configure");
    const char* source = nullptr;
    if (spvc_compiler_compile(compiler, &source) != SPVC_SUCCESS || !source) return failed("translate");
    return std::string(source);
}

}  // namespace relevo
