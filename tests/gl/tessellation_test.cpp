// The tessellation pipeline end to end: a quad patch covers the target, coloured by its tess coordinate, with 2*N*N triangles.
#include "app/gl/gpu_timer.h"
#include "app/gl/render_target.h"

#include "gl_test_support.h"

#include <cmath>
#include <cstdlib>

namespace relevo::gl::test {
namespace {

constexpr int kSize = 64;

class TessellationTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (HasFatalFailure()) return;
        auto rt = RenderTarget::create({kSize, kSize});
        ASSERT_TRUE(rt) << rt.error().message;
        target.emplace(std::move(*rt));
        vao = VertexArray::create();
    }

    void TearDown() override {
        if (ctx == nullptr) return;  // SetUp already failed; no GL call may run without a context
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glBindVertexArray(0);
        glUseProgram(0);
        GlTest::TearDown();
    }

    // One patch of four vertices into the target.
    void drawPatch(LinkedProgram& program) {
        target->bind();
        target->clear(glm::vec4(0.0f), 1.0f);
        program.use();
        glBindVertexArray(vao.id());
        glPatchParameteri(GL_PATCH_VERTICES, 4);
        glDrawArrays(GL_PATCHES, 0, 4);
    }

    std::optional<RenderTarget> target;
    VertexArray vao;
};

int expectedChannel(int pixel) {
    return static_cast<int>(std::lround((static_cast<double>(pixel) + 0.5) / kSize * 255.0));
}

TEST_F(TessellationTest, FullScreenPatchIsColouredByTessCoord) {
    const ProgramResult r = compileProgram(quadPatchSources());
    ASSERT_TRUE(r.ok()) << r.errorText();
    ASSERT_TRUE(r.program->set("uLevel", 8.0f));
    drawPatch(*r.program);
    const auto pixels = target->readPixelsRGBA8();
    ASSERT_EQ(pixels.size(), static_cast<std::size_t>(kSize * kSize * 4));

    int uncovered = 0;
    for (std::size_t i = 0; i < pixels.size(); i += 4)
        if (pixels[i + 3] != 255) ++uncovered;
    EXPECT_EQ(uncovered, 0) << "the patch should cover every pixel";

    // Rows come top first, so the image row y is GL row kSize-1-y and v grows upwards.
    for (auto [x, y] : {std::pair{0, 0}, {kSize - 1, 0}, {0, kSize - 1}, {kSize - 1, kSize - 1}, {32, 32}, {5, 40}}) {
        const std::size_t at = (static_cast<std::size_t>(y) * kSize + static_cast<std::size_t>(x)) * 4;
        const int glRow = kSize - 1 - y;
        EXPECT_NEAR(pixels[at + 0], expectedChannel(x), 2) << "u at " << x << "," << y;
        EXPECT_NEAR(pixels[at + 1], expectedChannel(glRow), 2) << "v at " << x << "," << y;
        EXPECT_EQ(pixels[at + 2], 0);
    }
}

TEST_F(TessellationTest, PrimitivesGeneratedIsTwoNSquared) {
    const ProgramResult r = compileProgram(quadPatchSources());
    ASSERT_TRUE(r.ok()) << r.errorText();
    for (int level : {1, 2, 3, 8, 16, 64}) {
        ASSERT_TRUE(r.program->set("uLevel", static_cast<float>(level)));
        const auto counts = PipelineStatistics::measure([&] { drawPatch(*r.program); });
        ASSERT_TRUE(counts.has_value());
        const auto expected = static_cast<std::uint64_t>(2 * level * level);
        EXPECT_EQ(counts->primitivesGenerated, expected) << "level " << level;
        if (PipelineStatistics::statisticsSupported()) {
            ASSERT_TRUE(counts->tessEvaluationInvocations.has_value());
            // Implementations may shade a shared vertex more than once, never less.
            EXPECT_GE(*counts->tessEvaluationInvocations, static_cast<std::uint64_t>((level + 1) * (level + 1)));
            EXPECT_EQ(counts->clippingInputPrimitives.value_or(0), expected) << "level " << level;
            EXPECT_GE(counts->fragmentShaderInvocations.value_or(0), static_cast<std::uint64_t>(kSize * kSize));
        } else {
            EXPECT_FALSE(counts->tessEvaluationInvocations.has_value());
        }
    }
}

TEST_F(TessellationTest, UniformColourReachesThePixels) {
    ProgramSources s = quadPatchSources();
    s.fragment = readShader("solid.frag");
    const ProgramResult r = compileProgram(s);
    ASSERT_TRUE(r.ok()) << r.errorText();
    r.program->set("uLevel", 4.0f);
    r.program->set("uColor", glm::vec4(1.0f, 0.5f, 0.0f, 1.0f));
    drawPatch(*r.program);
    const auto pixels = target->readPixelsRGBA8();
    ASSERT_FALSE(pixels.empty());
    EXPECT_EQ(pixels[0], 255);
    EXPECT_NEAR(pixels[1], 128, 1);
    EXPECT_EQ(pixels[2], 0);
    EXPECT_EQ(pixels[3], 255);
}

}  // namespace
}  // namespace relevo::gl::test
