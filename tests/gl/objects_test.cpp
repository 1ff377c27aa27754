// RAII handles: creation through DSA, moves transfer ownership, destruction deletes the name.
#include "app/gl/objects.h"

#include "gl_test_support.h"

#include <utility>

namespace relevo::gl::test {
namespace {

using ObjectsTest = GlTest;

TEST_F(ObjectsTest, MoveTransfersOwnershipAndResetDeletes) {
    Buffer a = Buffer::create();
    ASSERT_TRUE(a);
    const GLuint name = a.id();
    EXPECT_EQ(glIsBuffer(name), GL_TRUE);  // DSA creation makes the object exist without binding

    Buffer b = std::move(a);
    EXPECT_FALSE(a);  // NOLINT(bugprone-use-after-move): checking the moved-from state is the point
    EXPECT_EQ(b.id(), name);

    Buffer c;
    c = std::move(b);
    EXPECT_EQ(c.id(), name);
    c.reset();
    EXPECT_FALSE(c);
    EXPECT_EQ(glIsBuffer(name), GL_FALSE);
}

TEST_F(ObjectsTest, EveryKindCreates) {
    EXPECT_TRUE(VertexArray::create());
    EXPECT_TRUE(Texture::create(GL_TEXTURE_2D));
    EXPECT_TRUE(Framebuffer::create());
    EXPECT_TRUE(Renderbuffer::create());
    EXPECT_TRUE(Shader::create(GL_FRAGMENT_SHADER));
    EXPECT_TRUE(Program::create());
    Query q = Query::create(GL_TIME_ELAPSED);
    ASSERT_TRUE(q);
    EXPECT_EQ(glIsQuery(q.id()), GL_TRUE);
}

TEST_F(ObjectsTest, ReleaseKeepsTheName) {
    Texture t = Texture::create(GL_TEXTURE_2D);
    const GLuint name = t.release();
    EXPECT_FALSE(t);
    EXPECT_EQ(glIsTexture(name), GL_TRUE);
    glDeleteTextures(1, &name);
}

}  // namespace
}  // namespace relevo::gl::test
