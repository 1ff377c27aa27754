// Opening a headless GPU session for a preset.
#include "app/cli/gpu_session.h"

#include <filesystem>
#include <iostream>

#include "app/cli/preset_io.h"

namespace relevo::cli {

EvaluationPath evaluationPathFrom(const Args& args) {
    return args.choice(kPathFlag, {"specialised", "interpreted"}, "specialised") == "interpreted" ? EvaluationPath::Interpreted
                                                                                                   : EvaluationPath::Specialised;
}

std::optional<GpuSession> GpuSession::open(const Preset& preset, const std::string& presetPath, EvaluationPath path,
                                           bool fromFile) {
    GpuSession s;
    auto context = gl::HeadlessContext::create();
    if (!context) {
        std::cerr << "relevo: cannot create an OpenGL 4.5 context: " << context.error().message << "\n";  // several lines
        return std::nullopt;
    }
    s.context = std::move(*context);
    s.images = std::make_unique<OiioImageLoader>();
    s.renderer = std::make_unique<MaterialRenderer>(s.images.get(), std::filesystem::path(presetPath).parent_path().string(),
                                                    s.context->maxTessGenLevel());
    s.renderer->setEvaluationPath(path);
    Diagnostics diagnostics;
    if (!s.renderer->setGraph(preset.graph, diagnostics)) {
        if (!fromFile)
            for (Diagnostic& d : diagnostics) d.pointer.clear(), d.nodeId = -1;
        printDiagnostics(diagnostics, presetPath);
        return std::nullopt;
    }
    return s;
}

}  // namespace relevo::cli
