// GPU timing: the blocking measure, the non-stalling ring, and pipeline statistics availability.
#include "app/gl/gpu_timer.h"
#include "app/gl/render_target.h"

#include "gl_test_support.h"

#include <iostream>

namespace relevo::gl::test {
namespace {

class GpuTimerTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (HasFatalFailure()) return;
        program = compileProgram(quadPatchSources());
        ASSERT_TRUE(program.ok()) << program.errorText();
        program.program->set("uLevel", 16.0f);
        vao = VertexArray::create();
    }

    void TearDown() override {
        if (ctx == nullptr) return;  // SetUp already failed; no GL call may run without a context
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glBindVertexArray(0);
        glUseProgram(0);
        GlTest::TearDown();
    }

    // The target is bound and the draw warmed up before timing: llvmpipe loses a timer query's
    // start when the section begins a new scene and reports nanoseconds since boot instead.
    void work(const RenderTarget& rt) {
        rt.clear(glm::vec4(0.0f), 1.0f);
        program.program->use();
        glBindVertexArray(vao.id());
        glPatchParameteri(GL_PATCH_VERTICES, 4);
        glDrawArrays(GL_PATCHES, 0, 4);
    }

    ProgramResult program;
    VertexArray vao;
};

TEST_F(GpuTimerTest, MeasureIsNonNegative) {
    auto rt = RenderTarget::create({128, 128});
    ASSERT_TRUE(rt) << rt.error().message;
    rt->bind();
    work(*rt);
    glFinish();
    const double ms = GpuTimer::measure([&] { work(*rt); });
    EXPECT_GE(ms, 0.0);
    EXPECT_LT(ms, 60'000.0);
    std::cout << "tessellated quad draw: " << ms << " ms GPU\n";
}

TEST_F(GpuTimerTest, RingTimerYieldsAResultWithoutStalling) {
    auto rt = RenderTarget::create({128, 128});
    ASSERT_TRUE(rt) << rt.error().message;
    rt->bind();
    GpuTimer timer(3);
    EXPECT_FALSE(timer.latestMilliseconds().has_value());
    for (int frame = 0; frame < 10; ++frame) {
        timer.begin();
        work(*rt);
        timer.end();
        (void)timer.latestMilliseconds();
    }
    // After the GPU has drained, every outstanding result is available.
    glFinish();
    const auto ms = timer.latestMilliseconds();
    ASSERT_TRUE(ms.has_value());
    EXPECT_GE(*ms, 0.0);
    EXPECT_LT(*ms, 60'000.0);
    // end() without begin() and a second begin() are harmless.
    timer.end();
    timer.begin();
    timer.begin();
    timer.end();
}

TEST_F(GpuTimerTest, PipelineStatisticsAvailabilityFollowsTheExtension) {
    const bool ext = epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query") || epoxy_gl_version() >= 46;
    EXPECT_EQ(PipelineStatistics::statisticsSupported(), ext);
    PipelineStatistics stats;
    EXPECT_EQ(stats.statisticsAvailable(), ext);
    EXPECT_FALSE(stats.result().has_value()) << "no result before begin/end";
    stats.begin();
    stats.end();
    const auto counts = stats.result();
    ASSERT_TRUE(counts.has_value());
    EXPECT_EQ(counts->primitivesGenerated, 0u);
    EXPECT_EQ(counts->fragmentShaderInvocations.has_value(), ext);
}

}  // namespace
}  // namespace relevo::gl::test
