// The preview's multisampling (#17 item 1): drawn into a MultisampleTarget and resolved, a sphere's
// silhouette has partly covered pixels (alpha strictly between the clear's 0 and the surface's 1);
// drawn single-sampled it has none. The interior is the same surface either way.
#include <gtest/gtest.h>

#include "app/gl/multisample_target.h"
#include "tests/render/render_test_support.h"

namespace relevo::render_test {
namespace {

TEST_F(RenderTest, AMultisampledDrawResolvesToSmoothEdges) {
    FakeImageLoader images;
    MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
    Diagnostics d;
    ASSERT_TRUE(renderer.setGraph(loadPresetGraph(sourceDir() / "materials" / "lumpy.json"), d));
    RenderSettings settings = renderSettingsFor(loadPresetGraph(sourceDir() / "materials" / "lumpy.json").settings);
    const int w = 96, h = 72;
    const OrbitCamera camera = cameraAt(30, 20, 4.0);
    auto resolved = gl::RenderTarget::create({w, h, {gl::ColorFormat::RGBA8}, gl::DepthFormat::Depth24});
    ASSERT_TRUE(resolved);
    auto ms = gl::MultisampleTarget::create(w, h, 4);
    ASSERT_TRUE(ms) << ms.error().message;
    EXPECT_GE(ms->samples(), 2);
    ms->bind();
    ms->clear(glm::vec4(0.0f));
    glEnable(GL_DEPTH_TEST);
    ASSERT_TRUE(renderer.draw(ProgramKind::Tessellated, settings, camera, double(w) / h, d));
    glDisable(GL_DEPTH_TEST);
    ms->resolveInto(*resolved);
    const std::vector<std::uint8_t> smooth = resolved->readPixelsRGBA8();
    const Image single = drawVariant(renderer, ProgramKind::Tessellated, settings, camera, w, h);
    ASSERT_EQ(single.rgba.size(), smooth.size());
    int partial = 0, singlePartial = 0, covered = 0;
    for (std::size_t i = 3; i < smooth.size(); i += 4) {
        partial += smooth[i] > 0 && smooth[i] < 255;
        singlePartial += single.rgba[i] > 0 && single.rgba[i] < 255;
        covered += smooth[i] == 255;
    }
    EXPECT_GT(covered, w * h / 10) << "the sphere hardly shows";
    EXPECT_GT(partial, 20) << "no partly covered pixels on the silhouette: the draw was not multisampled";
    EXPECT_EQ(singlePartial, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace
}  // namespace relevo::render_test
