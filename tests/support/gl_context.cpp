// One context per test process and the fixture around it.
#include "tests/support/gl_context.h"

#include <cstdlib>
#include <filesystem>
#include <memory>

namespace relevo::test {
namespace {

// The program binary cache (app/gl/program_binary_cache.h) of this test process and the relevo runs
// it starts: a folder of its own, removed at exit, so no test reads another run's programs or writes
// to the user's cache. A RELEVO_PROGRAM_CACHE set from outside wins.
void useOwnProgramCache() {
    if (std::getenv("RELEVO_PROGRAM_CACHE")) return;
    static std::string folder = (std::filesystem::temp_directory_path() / "relevo-test-programs-XXXXXX").string();
    if (!::mkdtemp(folder.data())) return;
    ::setenv("RELEVO_PROGRAM_CACHE", folder.c_str(), 1);
    std::atexit([] {
        std::error_code ec;
        std::filesystem::remove_all(folder, ec);
    });
}

}  // namespace

gl::HeadlessContext* sharedGlContext(std::string& error) {
    static const bool ownCache = (useOwnProgramCache(), true);
    static_cast<void>(ownCache);
    static std::string creationError;
    static std::unique_ptr<gl::HeadlessContext> context = []() -> std::unique_ptr<gl::HeadlessContext> {
        gl::HeadlessContext::Options options;
        options.debug = true;
        auto created = gl::HeadlessContext::create(options);
        if (created) return std::move(*created);
        creationError = created.error().message;
        return nullptr;
    }();
    error = creationError;
    return context.get();
}

void GlContextTest::SetUp() {
    std::string error;
    ctx = sharedGlContext(error);
    ASSERT_NE(ctx, nullptr) << "no OpenGL 4.5 context: " << error;
    // Tests that make their own contexts leave none current; take ours back.
    ASSERT_TRUE(ctx->makeCurrent());
    while (glGetError() != GL_NO_ERROR) {
    }
    ctx->clearDebugMessages();
}

void GlContextTest::TearDown() {
    if (ctx == nullptr || !ctx->isCurrent()) return;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "test left a GL error behind";
}

}  // namespace relevo::test
