// A windowless OpenGL 4.5 core context made through EGL (device or Mesa surfaceless platform); rendering goes to FBOs.
#pragma once

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/result.h"

namespace relevo::gl {

enum class EglPlatform {
    Auto,         // device with a hardware GPU, else Mesa surfaceless, else device with any device
    Device,       // EGL_EXT_platform_device: what works on NVIDIA machines without X
    Surfaceless,  // EGL_MESA_platform_surfaceless: Mesa drivers such as llvmpipe
};

struct DebugMessage {
    GLenum source = 0;
    GLenum type = 0;
    GLenum severity = 0;
    GLuint id = 0;
    std::string text;
};

class HeadlessContext {
public:
    struct Options {
        // Auto lets RELEVO_EGL_PLATFORM=device|surfaceless choose; any other value forces that platform.
        EglPlatform platform = EglPlatform::Auto;
        // Requests a debug context and collects glDebugMessageCallback messages.
        bool debug = false;
        // Requests robust access with lose-context-on-reset when EGL offers it; falls back silently.
        bool robust = true;
    };

    // Never throws or aborts: the context (never null), current on the calling thread; or, when no GL
    // 4.5 core context can be made, a Gpu error whose message says why (several lines: each device tried).
    static Result<std::unique_ptr<HeadlessContext>> create(const Options& options);
    static Result<std::unique_ptr<HeadlessContext>> create();  // default Options

    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    bool makeCurrent();
    void releaseCurrent();
    bool isCurrent() const;

    const std::string& vendor() const { return vendor_; }
    const std::string& renderer() const { return renderer_; }
    const std::string& version() const { return version_; }
    int majorVersion() const { return major_; }
    int minorVersion() const { return minor_; }
    int maxTessGenLevel() const { return maxTessGenLevel_; }
    // "device" or "surfaceless".
    const std::string& platformName() const { return platformName_; }
    // Which EGL device was used (DRM node when known), empty for surfaceless.
    const std::string& deviceDescription() const { return deviceDescription_; }

    bool debugEnabled() const { return debug_ != nullptr; }
    std::vector<DebugMessage> debugMessages() const;
    void clearDebugMessages();

    // What the driver granted, read back from GL rather than assumed from the request.
    bool robustAccess() const { return robustAccess_; }
    bool loseContextOnReset() const { return loseContextOnReset_; }
    // True once glGetGraphicsResetStatus reports a reset; needs this context current and is only
    // meaningful with loseContextOnReset(). After a loss every GL object must be recreated.
    bool contextLost();

    EGLDisplay eglDisplay() const { return display_; }
    EGLContext eglContext() const { return context_; }

    // Shared with the GL callback, so it lives at a stable address.
    struct DebugLog {
        mutable std::mutex mutex;
        std::vector<DebugMessage> messages;
    };

private:
    HeadlessContext() = default;
    friend struct ContextBuilder;

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string platformName_;
    std::string deviceDescription_;
    std::string vendor_, renderer_, version_;
    int major_ = 0, minor_ = 0;
    int maxTessGenLevel_ = 0;
    bool robustAccess_ = false;
    bool loseContextOnReset_ = false;
    bool lost_ = false;
    std::unique_ptr<DebugLog> debug_;
};

}  // namespace relevo::gl
