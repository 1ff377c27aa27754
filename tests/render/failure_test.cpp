// Issue test 7: a compile failure is reported with the node it came from, is cached (not compiled
// again), and never crashes; a missing or corrupt image file fails `relevo render` with a message
// naming the file.
#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "core/graph_builder.h"
#include "core/preset.h"
#include "core/shader_library.h"
#include "render_test_support.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace relevo::render_test {
namespace {

// Points RELEVO_SHADER_DIR at a copy of shaders/ for the test's lifetime.
class ScopedShaderDir {
public:
    explicit ScopedShaderDir(const std::filesystem::path& dir) {
        if (const char* old = std::getenv("RELEVO_SHADER_DIR")) previous_ = old;
        ::setenv("RELEVO_SHADER_DIR", dir.c_str(), 1);
    }
    ~ScopedShaderDir() {
        if (previous_) ::setenv("RELEVO_SHADER_DIR", previous_->c_str(), 1);
        else ::unsetenv("RELEVO_SHADER_DIR");
    }

private:
    std::optional<std::string> previous_;
};



class FailureTest : public RenderTest {};

TEST_F(FailureTest, ABrokenNodeSnippetIsReportedOnItsNodeAndCompiledOnce) {
    const auto dir = freshTempDir("broken_shaders");
    std::filesystem::copy(sourceDir() / "shaders", dir, std::filesystem::copy_options::recursive);
    const auto snippet = dir / "nodes" / "stripes.glsl";
    std::string text = relevo::test::readBytes(snippet);
    const std::string good = "out_ = t * t - 0.5;";
    const auto at = text.find(good);
    ASSERT_NE(at, std::string::npos) << "nodes/stripes.glsl changed; update the test's breakage";
    // A syntax error: Mesa reports it with the #line source number (SemanticErrorInASnippet below
    // covers the errors it reports with source 0).
    text.replace(at, good.size(), "out_ = t * t - relevo_no_such_symbol + ;");
    const int brokenLine = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    relevo::test::writeBytes(snippet, text);
    ScopedShaderDir scoped(dir);
    ASSERT_NE(shaderFile("nodes/stripes.glsl")->find("relevo_no_such_symbol"), std::string::npos);

    const Graph graph = loadPresetGraph(sourceDir() / "materials" / "marble.json");
    NodeId stripes = -1;
    for (const Node& n : graph.nodes)
        if (n.type == "stripes") stripes = n.id;
    ASSERT_GT(stripes, 0);
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(graph, diagnostics));

    ctx->clearDebugMessages();
    EXPECT_EQ(renderer.program(ProgramKind::Tessellated, TessSpacing::Equal, diagnostics), nullptr);
    ASSERT_FALSE(diagnostics.empty());
    bool onStripes = false, pointsAtTheLine = false;
    for (const Diagnostic& d : diagnostics) {
        EXPECT_EQ(d.severity, Severity::Error);
        EXPECT_EQ(d.code, ErrorCode::Shader) << formatDiagnostic(d);
        onStripes = onStripes || d.nodeId == stripes;
        pointsAtTheLine = pointsAtTheLine || (d.file == "nodes/stripes.glsl" && d.line == brokenLine);
    }
    std::string all;
    for (const Diagnostic& d : diagnostics) all += formatDiagnostic(d) + "\n";
    EXPECT_TRUE(onStripes) << "no diagnostic on stripes node " << stripes << ":\n" << all;
    EXPECT_TRUE(pointsAtTheLine) << "no diagnostic at nodes/stripes.glsl:" << brokenLine << ":\n" << all;
    // Mesa reports every failed compile through the debug output; the cached failure makes none.
    const std::size_t firstMessages = ctx->debugMessages().size();
    EXPECT_GT(firstMessages, 0u) << "the driver said nothing about a failed compile: the cache check below would prove nothing";

    ctx->clearDebugMessages();
    Diagnostics again;
    EXPECT_EQ(renderer.program(ProgramKind::Tessellated, TessSpacing::Equal, again), nullptr);
    EXPECT_TRUE(ctx->debugMessages().empty()) << "the failed program was compiled again";
    EXPECT_FALSE(again.empty()) << "the cached failure must still be reported";

    // The other programs fail the same way and nothing crashes; drawing and baking report it.
    Diagnostics more;
    EXPECT_EQ(renderer.program(ProgramKind::Pom, TessSpacing::FractionalOdd, more), nullptr);
    EXPECT_FALSE(renderer.bake(16, RenderSettings{}, more));
    EXPECT_FALSE(renderer.draw(ProgramKind::Pom, RenderSettings{}, OrbitCamera{}, 1.0, more));
    EXPECT_FALSE(renderer.evaluate(randomPoints(4, 1.0, 1), std::nullopt, more));
    EXPECT_FALSE(more.empty());
}

TEST_F(FailureTest, ASemanticErrorInASnippetIsReportedOnItsNode) {
    // Mesa reports semantic errors with source-string 0; the line numbers still carry the origin.
    const auto dir = freshTempDir("semantic_shaders");
    std::filesystem::copy(sourceDir() / "shaders", dir, std::filesystem::copy_options::recursive);
    const auto snippet = dir / "nodes" / "stripes.glsl";
    std::string text = relevo::test::readBytes(snippet);
    const std::string good = "out_ = t * t - 0.5;";
    const auto at = text.find(good);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, good.size(), "out_ = t * t - relevo_undeclared_symbol;");
    const int brokenLine = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    relevo::test::writeBytes(snippet, text);
    ScopedShaderDir scoped(dir);
    const Graph graph = loadPresetGraph(sourceDir() / "materials" / "marble.json");
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(graph, diagnostics));
    EXPECT_EQ(renderer.program(ProgramKind::Tessellated, TessSpacing::Equal, diagnostics), nullptr);
    bool onStripes = false, pointsAtTheLine = false;
    std::string all;
    for (const Diagnostic& d : diagnostics) {
        onStripes = onStripes || (d.nodeId > 0 && graph.findNode(d.nodeId)->type == "stripes");
        pointsAtTheLine = pointsAtTheLine || (d.file == "nodes/stripes.glsl" && d.line == brokenLine);
        all += formatDiagnostic(d) + "\n";
    }
    EXPECT_TRUE(onStripes) << all;
    EXPECT_TRUE(pointsAtTheLine) << all;
}

// Image nodes take one texture unit each in every stage that samples them. One more than the
// driver's units allow (beyond the height and normal maps) fails with an error on the first node
// without a unit, before anything is compiled; one fewer draws.
TEST_F(FailureTest, MoreImageNodesThanTextureUnitsFailOnTheFirstNodeWithoutOne) {
    GLint units = 0;
    for (GLenum limit : {GL_MAX_TEXTURE_IMAGE_UNITS, GL_MAX_TESS_EVALUATION_TEXTURE_IMAGE_UNITS, GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS}) {
        GLint n = 0;
        glGetIntegerv(limit, &n);
        units = units ? std::min(units, n) : n;
    }
    ASSERT_GE(units, 16);  // GL 4.5's minimum
    const int allowed = units - kFirstImageUnit - 1;  // the surface programs' fragment stages sample the environment map too
    auto graphWith = [](int images, std::vector<NodeId>& imageNodes) {
        Graph g;
        GraphBuilder b(g);
        NodeId sum = b.constant(0.0);
        for (int i = 0; i < images; ++i) {
            const NodeId image = b.add("image_height");
            b.set(image, "path", ParamValue::makeString(kFakeImage));
            imageNodes.push_back(image);
            const NodeId add = b.add("add");
            b.link(sum, "out", add, "a").link(image, "out", add, "b");
            sum = add;
        }
        b.link(sum, "out", b.add("output"), "displacement");
        return g;
    };
    FakeImageLoader images;
    addFakeImages(images);
    MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
    std::vector<NodeId> fits, tooMany;
    Diagnostics ok;
    EXPECT_TRUE(renderer.setGraph(graphWith(allowed, fits), ok)) << formatDiagnostic(ok.empty() ? Diagnostic{} : ok.front());
    EXPECT_TRUE(renderer.program(ProgramKind::Tessellated, TessSpacing::Equal, ok));
    Diagnostics d;
    EXPECT_FALSE(renderer.setGraph(graphWith(allowed + 1, tooMany), d));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].severity, Severity::Error);
    EXPECT_EQ(d[0].code, ErrorCode::Gpu);
    // Emission order is the graph's evaluation order: the last image node is the one left over.
    EXPECT_EQ(d[0].nodeId, tooMany.back());
    EXPECT_NE(d[0].message.find("at most " + std::to_string(allowed) + " image nodes"), std::string::npos) << d[0].message;
}

// A preset whose only node reads the given image file, in its own folder.
std::filesystem::path imagePreset(const std::filesystem::path& dir, const std::string& image) {
    Preset preset;
    GraphBuilder b(preset.graph);
    const NodeId node = b.add("image_height");
    b.set(node, "path", ParamValue::makeString(image));
    b.link(node, "out", b.add("output"), "displacement");
    const auto path = dir / "image_preset.json";
    EXPECT_TRUE(relevo::test::succeeded(savePresetFile(preset, path.string())));
    return path;
}

void expectRenderFailsNaming(const std::filesystem::path& preset, const std::string& image) {
    const auto out = preset.parent_path() / "out.png";
    std::string output;
    const int status = runCommand(shellQuote(RELEVO_BINARY) + " render " + shellQuote(preset.string()) + " -o " +
                                      shellQuote(out.string()) + " --size 32x24 --bake-size 16 --tess 4",
                                  output);
    EXPECT_EQ(status, 1) << output;
    EXPECT_NE(output.find(image), std::string::npos) << "the message does not name " << image << ":\n" << output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ImageFailureTest, AMissingImageFailsRenderNamingTheFile) {
    const auto dir = freshTempDir("missing_image");
    expectRenderFailsNaming(imagePreset(dir, "no_such_height.png"), "no_such_height.png");
}

TEST(ImageFailureTest, ACorruptImageFailsRenderNamingTheFile) {
    const auto dir = freshTempDir("corrupt_image");
    relevo::test::writeBytes(dir / "corrupt_height.png", std::string("\x89PNG\r\n\x1a\n", 8) + "this is not the rest of a PNG file");
    expectRenderFailsNaming(imagePreset(dir, "corrupt_height.png"), "corrupt_height.png");
}

}  // namespace
}  // namespace relevo::render_test
