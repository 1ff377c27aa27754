// The code generator's text: deterministic, pruned, uniforms for values, #line markers that map back
// to nodes, and no preset string ever in the output.
#include <gtest/gtest.h>

#include "core/glsl_generator.h"
#include "core/graph_builder.h"
#include "core/preset.h"
#include "test_support.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

MaterialGlsl generate(const Graph& g, const GenerateOptions& o = {}) {
    const ValidatedGraph v = validate(g);
    EXPECT_TRUE(v.ok);
    return generateMaterial(g, v, o);
}

std::string assembled(ProgramKind kind, const Graph& g) {
    auto p = assembleProgram(kind, generate(g), TessSpacing::Equal);
    EXPECT_TRUE(test::succeeded(p));
    const StageSources& s = p->stages;
    return s.vertex + s.tessControl + s.tessEvaluation + s.fragment + s.compute;
}

TEST(GlslGenerator, DeterministicAndIndependentOfFileOrder) {
    const Graph g = thesisMarble();
    const MaterialGlsl a = generate(g), b = generate(g);
    EXPECT_EQ(a.code, b.code);
    Graph reversed = g;
    std::reverse(reversed.nodes.begin(), reversed.nodes.end());
    std::reverse(reversed.links.begin(), reversed.links.end());
    EXPECT_EQ(generate(reversed).code, a.code);
    for (ProgramKind k : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake, ProgramKind::Eval})
        EXPECT_EQ(assembled(k, g), assembled(k, reversed)) << programName(k);
}

TEST(GlslGenerator, ValuesAreUniformsSoEditsDoNotChangeTheSource) {
    Graph g = thesisMarble();
    const MaterialGlsl before = generate(g);
    g.findNode(9)->params["frequency"] = ParamValue::makeFloat(3.3);  // stripes
    g.findNode(3)->params["octaves"] = ParamValue::makeInt(7);        // turbulence
    EXPECT_EQ(generate(g).code, before.code);
    bool found = false;
    for (const UniformBinding& u : before.uniforms) found = found || (u.node == 9 && u.param == "frequency" && u.glslType == "float");
    EXPECT_TRUE(found);
}

TEST(GlslGenerator, StructuralEditsChangeTheSource) {
    Graph g = thesisLumpy();
    const std::string before = generate(g).code;
    GraphBuilder b(g);
    const NodeId abs = b.add("abs");
    g.links = {{{1, "out"}, {abs, "x"}}, {{abs, "out"}, {2, "displacement"}}};
    EXPECT_NE(generate(g).code, before);
}

TEST(GlslGenerator, PrunesNodesThatDoNotReachTheOutput) {
    Graph g = thesisLumpy();
    GraphBuilder b(g);
    const NodeId stray = b.add("ridged_multifractal");
    const MaterialGlsl m = generate(g);
    EXPECT_EQ(std::count(m.emittedNodes.begin(), m.emittedNodes.end(), stray), 0);
    EXPECT_EQ(m.code.find("node_ridged_multifractal"), std::string::npos);
    EXPECT_EQ(m.code.find("nodes/ridged_multifractal.glsl"), std::string::npos);
}

TEST(GlslGenerator, NoPresetStringReachesTheSource) {
    // Hostile text in every free-text field a preset has: exposed-parameter name, image path, description.
    const std::string hostile = "*/ } #define x 1 \\ void main() { discard; } /*";
    Preset p;
    p.description = hostile;
    GraphBuilder b(p.graph);
    const NodeId param = b.add("parameter");
    b.set(param, "name", ParamValue::makeString(hostile));
    const NodeId image = b.add("image_height");
    b.set(image, "path", ParamValue::makeString(hostile + ".png"));
    const NodeId add = b.add("add");
    b.link(param, "out", add, "a").link(image, "out", add, "b");
    b.link(add, "out", b.add("output"), "displacement");
    const std::string source = assembled(ProgramKind::Tessellated, p.graph) + assembled(ProgramKind::Pom, p.graph);
    EXPECT_EQ(source.find("discard"), std::string::npos);
    EXPECT_EQ(source.find("#define x"), std::string::npos);
    EXPECT_EQ(source.find(hostile), std::string::npos);
}

TEST(GlslGenerator, LineMarkersMapErrorsBackToNodes) {
    const Graph g = thesisMarble();
    auto p = assembleProgram(ProgramKind::Tessellated, generate(g), TessSpacing::Equal);
    ASSERT_TRUE(test::succeeded(p));
    // Node 9 (stripes) is called under #line 1 <kNodeSourceBase + 9>.
    EXPECT_NE(p->stages.tessEvaluation.find("#line " + std::to_string((kNodeSourceBase + 9) * 1000 + 1) + " " +
                                             std::to_string(kNodeSourceBase + 9) + "\n"),
              std::string::npos);
    // Source numbers are unique across the program's stages; find the TES template's.
    int tese = -1;
    for (const auto& [n, o] : p->origins)
        if (o.file == "programs/tessellated.tese") tese = n;
    ASSERT_GE(tese, 0);
    // Each origin's lines are numbered from source · 1000 (glsl::lineMarker).
    const auto at = [](int source, int line) { return std::to_string(source) + ":" + std::to_string(source * 1000 + line); };
    const int n9 = kNodeSourceBase + 9, n3 = kNodeSourceBase + 3, n5 = kNodeSourceBase + 5;
    const std::string log = at(tese, 3) + "(1): error: something in the template\n" + at(n9, 1) +
                            "(12): error: no matching function\n" + "ERROR: " + at(n3, 1) +
                            ": 'node_turbulence' : no matching overloaded function found\n" + std::to_string(n5) + "(" +
                            std::to_string(n5 * 1000 + 1) + ") : error C1008: undefined variable\n" +
                            // Mesa reports semantic errors with source 0: the line still names the node.
                            "0:" + std::to_string(n9 * 1000 + 1) + "(3): error: undeclared identifier\n";
    const auto mapped = mapShaderLog(log, p->origins);
    ASSERT_EQ(mapped.size(), 5u);
    EXPECT_EQ(mapped[0].origin.kind, SourceOrigin::Kind::Template);
    EXPECT_EQ(mapped[0].origin.file, "programs/tessellated.tese");
    EXPECT_EQ(mapped[0].line, 3);
    EXPECT_EQ(mapped[1].origin.kind, SourceOrigin::Kind::Node);
    EXPECT_EQ(mapped[1].origin.node, 9);
    EXPECT_EQ(mapped[2].origin.node, 3);   // glslang's format
    EXPECT_EQ(mapped[4].origin.node, 9);   // source 0, origin from the line
    EXPECT_EQ(mapped[4].line, 1);
    EXPECT_EQ(mapped[3].origin.node, 5);   // NVIDIA's format
}

TEST(GlslGenerator, LibraryFilesAreIncludedOnceAndMapped) {
    auto p = assembleProgram(ProgramKind::Pom, generate(thesisRidge()), TessSpacing::FractionalOdd);
    ASSERT_TRUE(test::succeeded(p));
    const std::string& frag = p->stages.fragment;
    std::size_t count = 0;
    for (std::size_t at = frag.find("float relevo_noise("); at != std::string::npos; at = frag.find("float relevo_noise(", at + 1)) ++count;
    EXPECT_EQ(count, 1u);
    EXPECT_EQ(frag.find("#pragma relevo"), std::string::npos);
    EXPECT_NE(p->stages.tessEvaluation.find("fractional_odd_spacing"), std::string::npos);
    bool noiseMapped = false;
    for (const auto& [n, o] : p->origins) noiseMapped = noiseMapped || o.file == "lib/noise.glsl";
    EXPECT_TRUE(noiseMapped);
}

TEST(GlslGenerator, ProbeDefaultsToTheDisplacement) {
    const MaterialGlsl plain = generate(thesisLumpy());
    EXPECT_NE(plain.code.find("vec3 relevo_probe("), std::string::npos);
    GenerateOptions o;
    o.probe = PinRef{1, "out"};
    EXPECT_NE(generate(thesisLumpy(), o).code.find("vec3(n1_0, 0.0, 0.0)"), std::string::npos);
}

}  // namespace
}  // namespace relevo
