// Headless context creation: version, tessellation limits, platform choice, robustness and debug output.
#include "gl_test_support.h"

#include <cstdlib>
#include <iostream>

namespace relevo::gl::test {
namespace {

using ContextTest = GlTest;

TEST_F(ContextTest, ReportsGl45CoreWithTessellation) {
    EXPECT_GE(ctx->majorVersion() * 10 + ctx->minorVersion(), 45) << ctx->version();
    EXPECT_GE(ctx->maxTessGenLevel(), 64);
    EXPECT_FALSE(ctx->vendor().empty());
    EXPECT_FALSE(ctx->renderer().empty());
    EXPECT_FALSE(ctx->version().empty());
    EXPECT_TRUE(ctx->platformName() == "device" || ctx->platformName() == "surfaceless") << ctx->platformName();
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
    std::cout << "GL: " << ctx->vendor() << " | " << ctx->renderer() << " | " << ctx->version()
              << " | platform " << ctx->platformName() << " " << ctx->deviceDescription()
              << " | max tess level " << ctx->maxTessGenLevel() << " | robust access " << ctx->robustAccess()
              << " lose-on-reset " << ctx->loseContextOnReset() << "\n";
}

TEST_F(ContextTest, DefaultOptionsMakeASecondContextThatIsNotLost) {
    auto created = HeadlessContext::create();
    ASSERT_TRUE(created) << created.error().message;
    std::unique_ptr<HeadlessContext> second = std::move(*created);
    EXPECT_TRUE(second->isCurrent());
    EXPECT_FALSE(second->debugEnabled());
    EXPECT_FALSE(second->contextLost());
    second.reset();
    // The shared context must survive the other context's destruction on the same display.
    ASSERT_TRUE(ctx->makeCurrent());
    EXPECT_GE(ctx->maxTessGenLevel(), 64);
    GLint level = 0;
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &level);
    EXPECT_EQ(level, ctx->maxTessGenLevel());
}

TEST_F(ContextTest, InvalidPlatformVariableGivesAnErrorNotACrash) {
    ASSERT_EQ(setenv("RELEVO_EGL_PLATFORM", "bogus", 1), 0);
    auto none = HeadlessContext::create();
    unsetenv("RELEVO_EGL_PLATFORM");
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().code, ErrorCode::Gpu);
    EXPECT_NE(none.error().message.find("RELEVO_EGL_PLATFORM"), std::string::npos) << none.error().message;
}

TEST_F(ContextTest, ForcedPlatformsEitherWorkOrExplainWhy) {
    for (EglPlatform platform : {EglPlatform::Device, EglPlatform::Surfaceless}) {
        HeadlessContext::Options options;
        options.platform = platform;
        auto forced = HeadlessContext::create(options);
        if (forced) {
            EXPECT_EQ((*forced)->platformName(), platform == EglPlatform::Device ? "device" : "surfaceless");
            EXPECT_GE((*forced)->maxTessGenLevel(), 64);
        } else {
            EXPECT_FALSE(forced.error().message.empty());
        }
        std::cout << (platform == EglPlatform::Device ? "device" : "surfaceless") << ": "
                  << (forced ? (*forced)->renderer() + " " + (*forced)->deviceDescription() : "failed: " + forced.error().message) << "\n";
    }
    ASSERT_TRUE(ctx->makeCurrent());
}

TEST_F(ContextTest, DebugCallbackCollectsErrors) {
    ASSERT_TRUE(ctx->debugEnabled());
    glEnable(0x1234);  // not a capability: GL_INVALID_ENUM, which a debug context must report
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    const auto messages = ctx->debugMessages();
    ASSERT_FALSE(messages.empty());
    EXPECT_EQ(messages.back().type, static_cast<GLenum>(GL_DEBUG_TYPE_ERROR));
    EXPECT_FALSE(messages.back().text.empty());
    ctx->clearDebugMessages();
    EXPECT_TRUE(ctx->debugMessages().empty());
}

}  // namespace
}  // namespace relevo::gl::test
