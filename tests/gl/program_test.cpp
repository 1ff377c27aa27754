// Program compilation: success, per-stage errors with driver logs, link errors, stage checks, caching, uniforms.
#include "app/gl/program.h"

#include "gl_test_support.h"

namespace relevo::gl::test {
namespace {

using ProgramTest = GlTest;

TEST_F(ProgramTest, TessellationPipelineLinks) {
    const ProgramResult r = compileProgram(quadPatchSources());
    ASSERT_TRUE(r.ok()) << r.errorText();
    EXPECT_TRUE(r.errors.empty());
    EXPECT_NE(r.program->id(), 0u);
    EXPECT_GE(r.program->uniformLocation("uLevel"), 0);
    EXPECT_EQ(r.program->uniformLocation("noSuchUniform"), -1);
}

TEST_F(ProgramTest, BrokenFragmentShaderNamesTheStageAndKeepsTheLog) {
    ProgramSources s = quadPatchSources();
    s.fragment = readShader("broken.frag");
    const ProgramResult r = compileProgram(s);
    EXPECT_FALSE(r.ok());
    ASSERT_EQ(r.errors.size(), 1u) << r.errorText();
    ASSERT_TRUE(r.errors[0].stage.has_value());
    EXPECT_EQ(*r.errors[0].stage, Stage::Fragment);
    EXPECT_FALSE(r.errors[0].log.empty());
    EXPECT_NE(r.errorText().find("fragment shader: "), std::string::npos) << r.errorText();
}

TEST_F(ProgramTest, EveryBrokenStageIsReported) {
    ProgramSources s = quadPatchSources();
    s.tessEvaluation = "this is not a shader";
    s.fragment = readShader("broken.frag");
    const ProgramResult r = compileProgram(s);
    ASSERT_EQ(r.errors.size(), 2u) << r.errorText();
    EXPECT_EQ(r.errors[0].stage, Stage::TessEvaluation);
    EXPECT_EQ(r.errors[1].stage, Stage::Fragment);
}

TEST_F(ProgramTest, LinkErrorHasNoStageButALog) {
    // The fragment stage reads vCoord, which the vertex stage alone never writes.
    ProgramSources s;
    s.vertex = readShader("patch.vert");
    s.fragment = readShader("tesscoord.frag");
    const ProgramResult r = compileProgram(s);
    EXPECT_FALSE(r.ok());
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_FALSE(r.errors[0].stage.has_value());
    EXPECT_FALSE(r.errors[0].log.empty());
    EXPECT_EQ(r.errors[0].describe().rfind("link: ", 0), 0u);
}

TEST_F(ProgramTest, InvalidStageCombinationsAreRejected) {
    EXPECT_FALSE(compileProgram(ProgramSources{}).ok());
    ProgramSources noVertex;
    noVertex.fragment = readShader("solid.frag");
    EXPECT_FALSE(compileProgram(noVertex).ok());
    ProgramSources mixed = quadPatchSources();
    mixed.compute = readShader("fill.comp");
    const ProgramResult r = compileProgram(mixed);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.errorText().empty());
}

TEST_F(ProgramTest, ComputeOnlyProgramRuns) {
    ProgramSources s;
    s.compute = readShader("fill.comp");
    const ProgramResult r = compileProgram(s);
    ASSERT_TRUE(r.ok()) << r.errorText();
    Buffer out = Buffer::create();
    const GLuint zero = 0;
    glNamedBufferStorage(out.id(), sizeof(GLuint), &zero, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, out.id());
    r.program->use();
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    GLuint value = 0;
    glGetNamedBufferSubData(out.id(), 0, sizeof(GLuint), &value);
    EXPECT_EQ(value, 42u);
    glUseProgram(0);
}

TEST_F(ProgramTest, CacheReturnsTheSameProgramAndDoesNotRecompileFailures) {
    ProgramCache cache;
    const ProgramSources good = quadPatchSources();
    const ProgramResult& a = cache.get(good);
    ASSERT_TRUE(a.ok()) << a.errorText();
    const ProgramResult& b = cache.get(good);
    EXPECT_EQ(a.program.get(), b.program.get());
    EXPECT_EQ(&a, &b);
    EXPECT_EQ(cache.compileCount(), 1u);

    ProgramSources bad = good;
    bad.fragment = readShader("broken.frag");
    const ProgramResult& c = cache.get(bad);
    EXPECT_FALSE(c.ok());
    EXPECT_EQ(cache.compileCount(), 2u);
    for (int frame = 0; frame < 5; ++frame) {
        const ProgramResult& again = cache.get(bad);
        EXPECT_FALSE(again.ok());
        EXPECT_EQ(again.errorText(), c.errorText());
    }
    EXPECT_EQ(cache.compileCount(), 2u);
    EXPECT_EQ(cache.size(), 2u);
    ASSERT_NE(cache.find(bad), nullptr);

    // Dropping an entry makes the next get compile again, e.g. after a driver reset.
    EXPECT_TRUE(cache.erase(bad));
    cache.get(bad);
    EXPECT_EQ(cache.compileCount(), 3u);
}

TEST(ProgramHash, DependsOnWhichStageHoldsTheText) {
    ProgramSources a, b;
    a.vertex = "abc";
    b.fragment = "abc";
    EXPECT_NE(hashSources(a), hashSources(b));
    ProgramSources c = a;
    EXPECT_EQ(hashSources(a), hashSources(c));
    c.vertex += " ";
    EXPECT_NE(hashSources(a), hashSources(c));
    // Text moving across a stage boundary must change the hash as well.
    ProgramSources d, e;
    d.vertex = "ab";
    d.tessControl = "c";
    e.vertex = "a";
    e.tessControl = "bc";
    EXPECT_NE(hashSources(d), hashSources(e));
}

TEST_F(ProgramTest, UniformSettersReportInactiveNames) {
    ProgramSources s = quadPatchSources();
    s.fragment = readShader("solid.frag");
    const ProgramResult r = compileProgram(s);
    ASSERT_TRUE(r.ok()) << r.errorText();
    LinkedProgram& p = *r.program;
    EXPECT_TRUE(p.set("uColor", glm::vec4(0.1f, 0.2f, 0.3f, 0.4f)));
    EXPECT_TRUE(p.set("uLevel", 3.0f));
    EXPECT_FALSE(p.set("uMissing", 1.0f));
    EXPECT_FALSE(p.set("uMissing", glm::mat4(1.0f)));
    glm::vec4 readBack(0.0f);
    glGetUniformfv(p.id(), p.uniformLocation("uColor"), &readBack.x);
    EXPECT_FLOAT_EQ(readBack.y, 0.2f);
    const float raw[4] = {0.5f, 0.6f, 0.7f, 0.8f};
    EXPECT_TRUE(p.setVec4("uColor", raw));
    glGetUniformfv(p.id(), p.uniformLocation("uColor"), &readBack.x);
    EXPECT_FLOAT_EQ(readBack.w, 0.8f);
}

}  // namespace
}  // namespace relevo::gl::test
