// One context per test process and the fixture around it.
#include "tests/support/gl_context.h"

#include <memory>

namespace relevo::test {

gl::HeadlessContext* sharedGlContext(std::string& error) {
    static std::string creationError;
    static std::unique_ptr<gl::HeadlessContext> context = [] {
        gl::HeadlessContext::Options options;
        options.debug = true;
        return gl::HeadlessContext::create(options, creationError);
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
