// Render targets: completeness, top-row-first readback for RGBA8 and float attachments, and bad requests.
#include "app/gl/render_target.h"

#include "gl_test_support.h"

namespace relevo::gl::test {
namespace {

class RenderTargetTest : public GlTest {
protected:
    void TearDown() override {
        if (ctx == nullptr) return;  // SetUp already failed; no GL call may run without a context
        glDisable(GL_SCISSOR_TEST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        GlTest::TearDown();
    }
};

TEST_F(RenderTargetTest, Rgba8ReadbackIsTopRowFirst) {
    auto rt = RenderTarget::create({8, 4});
    ASSERT_TRUE(rt) << rt.error().message;
    rt->clear(glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    // GL's row 0 is the bottom: paint the bottom row red and the left column green.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 8, 1);
    rt->clear(glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    glScissor(0, 0, 1, 4);
    rt->clear(glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
    glDisable(GL_SCISSOR_TEST);

    const auto px = rt->readPixelsRGBA8();
    ASSERT_EQ(px.size(), 8u * 4u * 4u);
    auto at = [&](int x, int y) { return &px[(static_cast<std::size_t>(y) * 8 + static_cast<std::size_t>(x)) * 4]; };
    EXPECT_EQ(at(7, 0)[2], 255) << "top row is the blue clear";
    EXPECT_EQ(at(7, 0)[0], 0);
    EXPECT_EQ(at(7, 3)[0], 255) << "last row returned is GL's bottom row";
    EXPECT_EQ(at(7, 3)[2], 0);
    EXPECT_EQ(at(0, 0)[1], 255) << "column 0 is the left edge";
    EXPECT_EQ(at(1, 0)[1], 0);
}

TEST_F(RenderTargetTest, FloatAttachmentsReadBackTopRowFirst) {
    RenderTargetDesc desc;
    desc.width = 4;
    desc.height = 3;
    desc.colors = {ColorFormat::RGBA8, ColorFormat::R32F, ColorFormat::RGBA32F};
    desc.depth = DepthFormat::Depth32F;
    auto rt = RenderTarget::create(desc);
    ASSERT_TRUE(rt) << rt.error().message;
    EXPECT_EQ(rt->colorCount(), 3u);
    EXPECT_NE(rt->depthTexture(), 0u);
    rt->clear(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 4, 1);
    const float big[4] = {-3.5f, 10.0f, 1e6f, 2.0f};  // beyond [0,1]: proves nothing clamps
    glClearNamedFramebufferfv(rt->framebuffer(), GL_COLOR, 1, big);
    glClearNamedFramebufferfv(rt->framebuffer(), GL_COLOR, 2, big);
    glDisable(GL_SCISSOR_TEST);

    const auto r = rt->readPixelsFloat(1);
    ASSERT_EQ(r.size(), 12u);
    EXPECT_FLOAT_EQ(r[0], 0.25f);
    EXPECT_FLOAT_EQ(r[2 * 4 + 3], -3.5f);

    const auto rgba = rt->readPixelsFloat(2);
    ASSERT_EQ(rgba.size(), 48u);
    EXPECT_FLOAT_EQ(rgba[1], 0.5f);
    EXPECT_FLOAT_EQ(rgba[2], 0.75f);
    EXPECT_FLOAT_EQ(rgba[(2 * 4) * 4 + 2], 1e6f);

    EXPECT_TRUE(rt->readPixelsRGBA8(1).empty()) << "float attachment is not RGBA8";
    EXPECT_TRUE(rt->readPixelsFloat(0).empty()) << "RGBA8 attachment is not float";
    EXPECT_TRUE(rt->readPixelsFloat(7).empty());
    EXPECT_EQ(rt->readPixelsRGBA8(0).size(), 48u);
}

TEST_F(RenderTargetTest, BadRequestsFailWithAMessage) {
    const auto empty = RenderTarget::create({0, 16});
    ASSERT_FALSE(empty);
    EXPECT_EQ(empty.error().code, ErrorCode::Gpu);
    EXPECT_FALSE(empty.error().message.empty());
    RenderTargetDesc none;
    none.width = 4;
    none.height = 4;
    none.colors.clear();
    none.depth = DepthFormat::None;
    const auto nothing = RenderTarget::create(none);
    ASSERT_FALSE(nothing);
    EXPECT_FALSE(nothing.error().message.empty());
}

TEST_F(RenderTargetTest, DepthOnlyTargetIsComplete) {
    RenderTargetDesc desc;
    desc.width = 16;
    desc.height = 16;
    desc.colors.clear();
    auto rt = RenderTarget::create(desc);
    ASSERT_TRUE(rt) << rt.error().message;
    EXPECT_TRUE(rt->readPixelsRGBA8().empty());
}

}  // namespace
}  // namespace relevo::gl::test
