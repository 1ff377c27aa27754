// Creates the headless EGL + OpenGL 4.5 core context: platform choice, context attributes, capability queries.
#include "app/gl/headless_context.h"

#include <dlfcn.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>

namespace relevo::gl {

namespace {

// epoxy aborts the process when it cannot dlopen libEGL or a desktop GL library, so probe them first.
bool libraryLoadable(const char* name) {
    void* handle = dlopen(name, RTLD_LAZY | RTLD_LOCAL);
    // Kept open on purpose: epoxy opens the same library and unloading it in between gains nothing.
    return handle != nullptr;
}

bool hasToken(const char* list, std::string_view token) {
    if (list == nullptr) return false;
    std::string_view rest(list);
    while (!rest.empty()) {
        const auto space = rest.find(' ');
        const auto word = rest.substr(0, space);
        if (word == token) return true;
        if (space == std::string_view::npos) break;
        rest.remove_prefix(space + 1);
    }
    return false;
}

std::string eglErrorName(EGLint code) {
    switch (code) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
        default: return "EGL error " + std::to_string(code);
    }
}

std::string lastEglError() { return eglErrorName(eglGetError()); }

// eglTerminate is not reference counted and a platform display is shared by everyone who asks for
// it, so count our own users and terminate only when the last context on a display goes away.
std::mutex displayMutex;
std::map<EGLDisplay, int> displayUsers;

bool acquireDisplay(EGLDisplay display, std::string& error) {
    std::lock_guard lock(displayMutex);
    int& users = displayUsers[display];
    if (users == 0) {
        EGLint major = 0, minor = 0;
        if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
            displayUsers.erase(display);
            error = "eglInitialize failed: " + lastEglError();
            return false;
        }
    }
    ++users;
    return true;
}

void releaseDisplay(EGLDisplay display) {
    std::lock_guard lock(displayMutex);
    auto it = displayUsers.find(display);
    if (it == displayUsers.end()) return;
    if (--it->second == 0) {
        eglTerminate(display);
        displayUsers.erase(it);
    }
}

void GLAPIENTRY debugCallback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                              const GLchar* message, const void* user) {
    auto* log = static_cast<HeadlessContext::DebugLog*>(const_cast<void*>(user));
    DebugMessage m;
    m.source = source;
    m.type = type;
    m.id = id;
    m.severity = severity;
    m.text = length >= 0 ? std::string(message, static_cast<std::size_t>(length)) : std::string(message);
    std::lock_guard lock(log->mutex);
    // Bounded so a driver spamming every draw cannot grow memory without limit.
    if (log->messages.size() < 4096) log->messages.push_back(std::move(m));
}

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s != nullptr ? std::string(s) : std::string();
}

}  // namespace

// Friend of HeadlessContext so it can fill the private members while probing displays.
struct ContextBuilder {
    const HeadlessContext::Options& options;
    std::string failures;  // one line per attempt, returned when everything fails

    void note(const std::string& line) {
        // Both device passes can fail for the same reason; say it once.
        if (failures.find(line) != std::string::npos) return;
        if (!failures.empty()) failures += "\n";
        failures += line;
    }

    // Builds a context on an already obtained (not yet initialised) display, or returns null.
    std::unique_ptr<HeadlessContext> tryDisplay(EGLDisplay display, const std::string& platform,
                                                const std::string& device) {
        const std::string where = platform + (device.empty() ? "" : " (" + device + ")");
        std::string error;
        if (!acquireDisplay(display, error)) {
            note(where + ": " + error);
            return nullptr;
        }
        auto ctx = build(display, error);
        if (!ctx) {
            releaseDisplay(display);
            note(where + ": " + error);
            return nullptr;
        }
        ctx->platformName_ = platform;
        ctx->deviceDescription_ = device;
        return ctx;
    }

    std::unique_ptr<HeadlessContext> build(EGLDisplay display, std::string& error) {
        const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
        const char* versionText = eglQueryString(display, EGL_VERSION);
        int eglMajor = 0, eglMinor = 0;
        if (versionText != nullptr) std::sscanf(versionText, "%d.%d", &eglMajor, &eglMinor);
        const bool egl15 = eglMajor > 1 || (eglMajor == 1 && eglMinor >= 5);

        if (!hasToken(eglQueryString(display, EGL_CLIENT_APIS), "OpenGL")) {
            error = "display does not offer desktop OpenGL (EGL_CLIENT_APIS lacks OpenGL)";
            return nullptr;
        }
        // Without surfaceless contexts there is nothing to make current short of a pbuffer.
        if (!hasToken(extensions, "EGL_KHR_surfaceless_context")) {
            error = "EGL_KHR_surfaceless_context is not supported";
            return nullptr;
        }
        // Version and profile attributes exist only with EGL 1.5 or KHR_create_context.
        const bool khrCreate = hasToken(extensions, "EGL_KHR_create_context");
        if (!egl15 && !khrCreate) {
            error = "cannot request an OpenGL 4.5 core context (needs EGL 1.5 or EGL_KHR_create_context)";
            return nullptr;
        }
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
            error = "eglBindAPI(EGL_OPENGL_API) failed: " + lastEglError();
            return nullptr;
        }

        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!hasToken(extensions, "EGL_KHR_no_config_context")) {
            // Any config that can render desktop GL; the surface type is irrelevant as none is created.
            const std::array<std::array<EGLint, 5>, 2> tries{{
                {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE},
                {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_NONE},
            }};
            EGLint count = 0;
            for (const auto& attribs : tries) {
                if (eglChooseConfig(display, attribs.data(), &config, 1, &count) == EGL_TRUE && count > 0) break;
            }
            if (count <= 0) {
                error = "no EGL config renders desktop OpenGL";
                return nullptr;
            }
        }

        // Robustness is tried the ways EGL spells it, then dropped; debug is dropped last of all.
        enum class Robust { Ext, Core, None };
        std::vector<std::pair<Robust, bool>> attempts;
        const bool extRobust = hasToken(extensions, "EGL_EXT_create_context_robustness");
        for (bool debug : options.debug ? std::vector<bool>{true, false} : std::vector<bool>{false}) {
            if (options.robust && extRobust) attempts.emplace_back(Robust::Ext, debug);
            if (options.robust && (egl15 || khrCreate)) attempts.emplace_back(Robust::Core, debug);
            attempts.emplace_back(Robust::None, debug);
        }

        EGLContext context = EGL_NO_CONTEXT;
        std::string attemptErrors;
        for (const auto& [robust, debug] : attempts) {
            std::vector<EGLint> a{EGL_CONTEXT_MAJOR_VERSION_KHR, 4, EGL_CONTEXT_MINOR_VERSION_KHR, 5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR};
            EGLint flags = 0;
            if (debug) flags |= EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR;
            if (robust == Robust::Ext) {
                a.insert(a.end(), {EGL_CONTEXT_OPENGL_ROBUST_ACCESS_EXT, EGL_TRUE,
                                   EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY_EXT, EGL_LOSE_CONTEXT_ON_RESET_EXT});
            } else if (robust == Robust::Core) {
                flags |= EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR;
                a.insert(a.end(), {EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY_KHR, EGL_LOSE_CONTEXT_ON_RESET_KHR});
            }
            if (flags != 0) a.insert(a.end(), {EGL_CONTEXT_FLAGS_KHR, flags});
            a.push_back(EGL_NONE);
            context = eglCreateContext(display, config, EGL_NO_CONTEXT, a.data());
            if (context != EGL_NO_CONTEXT) break;
            attemptErrors += (attemptErrors.empty() ? "" : ", ") + lastEglError();
        }
        if (context == EGL_NO_CONTEXT) {
            error = "eglCreateContext for OpenGL 4.5 core failed (" + attemptErrors + ")";
            return nullptr;
        }
        if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
            error = "eglMakeCurrent without a surface failed: " + lastEglError();
            eglDestroyContext(display, context);
            return nullptr;
        }

        std::unique_ptr<HeadlessContext> ctx(new HeadlessContext());
        ctx->display_ = display;
        ctx->context_ = context;

        glGetIntegerv(GL_MAJOR_VERSION, &ctx->major_);
        glGetIntegerv(GL_MINOR_VERSION, &ctx->minor_);
        if (ctx->major_ < 4 || (ctx->major_ == 4 && ctx->minor_ < 5)) {
            error = "driver gave OpenGL " + std::to_string(ctx->major_) + "." + std::to_string(ctx->minor_) +
                    ", 4.5 is required (" + glString(GL_RENDERER) + ")";
            // The destructor would terminate a display we have not counted yet; undo by hand.
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(display, context);
            ctx->display_ = EGL_NO_DISPLAY;
            ctx->context_ = EGL_NO_CONTEXT;
            return nullptr;
        }
        ctx->vendor_ = glString(GL_VENDOR);
        ctx->renderer_ = glString(GL_RENDERER);
        ctx->version_ = glString(GL_VERSION);
        glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &ctx->maxTessGenLevel_);

        GLint contextFlags = 0;
        glGetIntegerv(GL_CONTEXT_FLAGS, &contextFlags);
        GLint strategy = 0;
        glGetIntegerv(GL_RESET_NOTIFICATION_STRATEGY, &strategy);
        ctx->robustAccess_ = (contextFlags & GL_CONTEXT_FLAG_ROBUST_ACCESS_BIT) != 0;
        ctx->loseContextOnReset_ = strategy == GL_LOSE_CONTEXT_ON_RESET;

        if (options.debug && (contextFlags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0) {
            ctx->debug_ = std::make_unique<HeadlessContext::DebugLog>();
            glEnable(GL_DEBUG_OUTPUT);
            // Synchronous so messages arrive on the calling thread, next to the call that caused them.
            glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
            glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
            glDebugMessageCallback(debugCallback, ctx->debug_.get());
        }
        return ctx;
    }

    std::unique_ptr<HeadlessContext> trySurfaceless() {
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!hasToken(client, "EGL_MESA_platform_surfaceless") || !hasToken(client, "EGL_EXT_platform_base")) {
            note("surfaceless: EGL_MESA_platform_surfaceless is not offered by this EGL");
            return nullptr;
        }
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY) {
            note("surfaceless: eglGetPlatformDisplayEXT failed: " + lastEglError());
            return nullptr;
        }
        return tryDisplay(display, "surfaceless", "");
    }

    // One pass over the devices of one kind: hardware GPUs, or Mesa's software device. The
    // software pass always follows a hardware pass, so together they cover every device once.
    std::unique_ptr<HeadlessContext> tryDevices(bool hardware) {
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        const bool enumeration =
            hasToken(client, "EGL_EXT_device_enumeration") || hasToken(client, "EGL_EXT_device_base");
        if (!enumeration || !hasToken(client, "EGL_EXT_platform_device") ||
            !hasToken(client, "EGL_EXT_platform_base")) {
            note("device: EGL_EXT_device_enumeration / EGL_EXT_platform_device are not offered by this EGL");
            return nullptr;
        }
        const bool query = hasToken(client, "EGL_EXT_device_query") || hasToken(client, "EGL_EXT_device_base");
        std::array<EGLDeviceEXT, 32> devices{};
        EGLint count = 0;
        if (eglQueryDevicesEXT(static_cast<EGLint>(devices.size()), devices.data(), &count) != EGL_TRUE ||
            count <= 0) {
            note("device: no EGL devices found");
            return nullptr;
        }
        int skipped = 0;
        for (EGLint i = 0; i < count; ++i) {
            EGLDeviceEXT device = devices[static_cast<std::size_t>(i)];
            const char* deviceExtensions = query ? eglQueryDeviceStringEXT(device, EGL_EXTENSIONS) : nullptr;
            const bool software = hasToken(deviceExtensions, "EGL_MESA_device_software");
            if (software == hardware) {
                ++skipped;
                continue;
            }
            std::string description = "device " + std::to_string(i);
            if (hasToken(deviceExtensions, "EGL_EXT_device_drm")) {
                if (const char* file = eglQueryDeviceStringEXT(device, EGL_DRM_DEVICE_FILE_EXT))
                    description += " " + std::string(file);
            }
            if (software) description += " software";
            EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
            if (display == EGL_NO_DISPLAY) {
                note("device (" + description + "): eglGetPlatformDisplayEXT failed: " + lastEglError());
                continue;
            }
            if (auto ctx = tryDisplay(display, "device", description)) return ctx;
        }
        if (skipped == count)
            note(std::string("device: no ") + (hardware ? "hardware" : "software") + " EGL device among " +
                 std::to_string(count));
        return nullptr;
    }
};

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create() { return create(Options{}); }

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(const Options& options) {
    const auto failed = [](std::string why) { return Diagnostic::error(ErrorCode::Gpu, std::move(why)); };
    if (!libraryLoadable("libEGL.so.1")) return failed("cannot load libEGL.so.1 (is an EGL driver installed?)");
    if (!libraryLoadable("libOpenGL.so.0") && !libraryLoadable("libGL.so.1")) return failed("cannot load libOpenGL.so.0 or libGL.so.1");

    EglPlatform platform = options.platform;
    if (platform == EglPlatform::Auto) {
        if (const char* env = std::getenv("RELEVO_EGL_PLATFORM"); env != nullptr && *env != '\0') {
            const std::string_view value(env);
            if (value == "device") {
                platform = EglPlatform::Device;
            } else if (value == "surfaceless") {
                platform = EglPlatform::Surfaceless;
            } else {
                return failed("RELEVO_EGL_PLATFORM='" + std::string(value) + "' is not one of device, surfaceless");
            }
        }
    }

    ContextBuilder builder{options, {}};
    std::unique_ptr<HeadlessContext> ctx;
    switch (platform) {
        case EglPlatform::Device:
            ctx = builder.tryDevices(true);
            if (!ctx) ctx = builder.tryDevices(false);
            break;
        case EglPlatform::Surfaceless:
            ctx = builder.trySurfaceless();
            break;
        case EglPlatform::Auto:
            ctx = builder.tryDevices(true);
            if (!ctx) ctx = builder.trySurfaceless();
            if (!ctx) ctx = builder.tryDevices(false);
            break;
    }
    if (!ctx) return failed("no OpenGL 4.5 core context could be created:\n" + builder.failures);
    return ctx;
}

HeadlessContext::~HeadlessContext() {
    if (context_ != EGL_NO_CONTEXT) {
        // Only drop our own context; another HeadlessContext may be current on this thread.
        if (eglGetCurrentContext() == context_)
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        releaseDisplay(display_);
    }
}

bool HeadlessContext::makeCurrent() {
    // Another thread may have bound a different API since creation; the bound API is per thread.
    eglBindAPI(EGL_OPENGL_API);
    return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

void HeadlessContext::releaseCurrent() {
    if (isCurrent()) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

bool HeadlessContext::isCurrent() const { return eglGetCurrentContext() == context_; }

std::vector<DebugMessage> HeadlessContext::debugMessages() const {
    if (!debug_) return {};
    std::lock_guard lock(debug_->mutex);
    return debug_->messages;
}

void HeadlessContext::clearDebugMessages() {
    if (!debug_) return;
    std::lock_guard lock(debug_->mutex);
    debug_->messages.clear();
}

bool HeadlessContext::contextLost() {
    // A lost context stays lost; once seen, remember it instead of asking again.
    if (!lost_ && glGetGraphicsResetStatus() != GL_NO_ERROR) lost_ = true;
    return lost_;
}

}  // namespace relevo::gl
