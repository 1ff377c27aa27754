// One context per test process, the GlTest fixture, and shader file loading.
#include "gl_test_support.h"

#include <fstream>
#include <memory>
#include <sstream>

namespace relevo::gl::test {

HeadlessContext* sharedContext(std::string& error) {
    static std::string creationError;
    static std::unique_ptr<HeadlessContext> context = [] {
        HeadlessContext::Options options;
        options.debug = true;
        return HeadlessContext::create(options, creationError);
    }();
    error = creationError;
    return context.get();
}

std::string readShader(const std::string& name) {
    const std::string path = std::string(RELEVO_GL_TEST_DATA) + "/" + name;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        ADD_FAILURE() << "cannot read test shader " << path;
        return {};
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

ProgramSources quadPatchSources() {
    ProgramSources s;
    s.vertex = readShader("patch.vert");
    s.tessControl = readShader("quad.tesc");
    s.tessEvaluation = readShader("quad.tese");
    s.fragment = readShader("tesscoord.frag");
    return s;
}

void GlTest::SetUp() {
    std::string error;
    ctx = sharedContext(error);
    ASSERT_NE(ctx, nullptr) << "no OpenGL context: " << error;
    // Tests that make their own contexts leave none current; take ours back.
    ASSERT_TRUE(ctx->makeCurrent());
    while (glGetError() != GL_NO_ERROR) {
    }
    ctx->clearDebugMessages();
}

void GlTest::TearDown() {
    if (ctx == nullptr || !ctx->isCurrent()) return;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "test left a GL error behind";
}

}  // namespace relevo::gl::test
