// Issue test 1: every shipped preset and every node type compiles and links for every program kind
// (Tessellated, Pom, Bake, Eval, Mesh), with every tessellation spacing for the two surface programs; the
// presets also with every normals choice and POM height source (ProgramVariant).
#include <set>

#include "core/eval.h"
#include "render_test_support.h"

namespace relevo::render_test {
namespace {

const TessSpacing kSpacings[] = {TessSpacing::Equal, TessSpacing::FractionalEven, TessSpacing::FractionalOdd};

std::string describe(const Diagnostics& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += formatDiagnostic(d) + "\n";
    return text;
}

// The variants a kind is compiled in: every spacing for the surface programs (default normals), and
// with everyChoice the other normals choices and (POM) the graph as height source.
std::vector<ProgramVariant> variantsOf(ProgramKind kind, bool everyChoice) {
    const bool surface = kind == ProgramKind::Tessellated || kind == ProgramKind::Pom;
    std::vector<ProgramVariant> variants;
    for (TessSpacing spacing : kSpacings)
        if (surface || spacing == TessSpacing::Equal) variants.emplace_back(spacing);  // no tessellation stage to vary
    if (!everyChoice || kind == ProgramKind::Eval) return variants;
    for (NormalSource normals : {NormalSource::FiniteDifferences, NormalSource::NormalMap}) {
        ProgramVariant v;
        v.normals = normals;
        variants.push_back(v);
    }
    if (kind == ProgramKind::Pom) {
        ProgramVariant v;
        v.pomHeight = PomHeightSource::Graph;
        variants.push_back(v);
    }
    return variants;
}

// Compiles every kind and variant of the renderer's current graph; returns how many programs linked.
int compileEveryProgram(MaterialRenderer& renderer, const std::string& what, bool everyChoice = false) {
    int linked = 0;
    for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake, ProgramKind::Eval, ProgramKind::Mesh}) {
        for (const ProgramVariant& variant : variantsOf(kind, everyChoice)) {
            Diagnostics diagnostics;
            gl::LinkedProgram* program = renderer.program(kind, variant, diagnostics);
            EXPECT_NE(program, nullptr) << what << ": " << programName(kind) << " (" << spacingName(variant.spacing) << ", "
                                        << normalSourceName(variant.normals) << " normals, POM heights "
                                        << pomHeightSourceName(variant.pomHeight) << ") does not compile:\n"
                                        << describe(diagnostics);
            if (program) {
                GLint status = 0;
                glGetProgramiv(program->id(), GL_LINK_STATUS, &status);
                EXPECT_EQ(status, GL_TRUE);
                ++linked;
            }
        }
    }
    return linked;
}

class CompileTest : public RenderTest {};

TEST_F(CompileTest, EveryShippedPresetCompilesForEveryProgramAndSpacing) {
    const auto presets = shippedPresets();
    ASSERT_GE(presets.size(), 8u) << "materials/ lost presets";
    for (const auto& path : presets) {
        const Graph graph = loadPresetGraph(path);
        MaterialRenderer renderer(nullptr, path.parent_path().string(), maxTessLevel());
        Diagnostics diagnostics;
        ASSERT_TRUE(renderer.setGraph(graph, diagnostics)) << path << ":\n" << describe(diagnostics);
        // tess 3 spacings + 2 normals, POM 3 + 2 + graph heights, bake 1 + 2, eval 1.
        EXPECT_EQ(compileEveryProgram(renderer, path.filename().string(), true), 18) << path;
    }
}

TEST_F(CompileTest, EveryNodeTypeCompilesForEveryProgramAndSpacing) {
    FakeImageLoader images;
    addFakeImages(images);
    std::set<std::string> covered;
    for (const NodeDef& def : nodeLibrary()) {
        const NodeTypeGraph t = graphForNodeType(def);
        MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
        Diagnostics diagnostics;
        ASSERT_TRUE(renderer.setGraph(t.graph, diagnostics)) << def.type << ":\n" << describe(diagnostics);
        // Every subject must survive pruning into the drawn programs, or the compile proves nothing.
        for (NodeId id : t.subjects) {
            if (def.type == kOutputNodeType) continue;  // the generator reads the output's inputs directly
            const auto& emitted = renderer.material().emittedNodes;
            EXPECT_NE(std::find(emitted.begin(), emitted.end(), id), emitted.end()) << def.type << " node " << id << " was pruned";
        }
        if (compileEveryProgram(renderer, def.type) == 9) covered.insert(def.type);
    }
    EXPECT_EQ(covered.size(), nodeLibrary().size());
}

}  // namespace
}  // namespace relevo::render_test
