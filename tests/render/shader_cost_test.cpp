// Issue #13 item 1: the code each driver compiles grows linearly with the graph — Perlin batches and
// octave groups share one loop among the noise nodes, noise tables are textures, and a stage holds
// one copy of the graph — and a 64-noise-node graph compiles and draws on llvmpipe in bounded time
// (before octave groups, four summed fbm nodes did not finish in 300 s).
#include <chrono>

#include "core/graph_builder.h"
#include "core/preset.h"
#include "render_test_support.h"
#include "tests/support/status.h"

namespace relevo::render_test {
namespace {

// n noise nodes of the four noise types in turn (noise, fbm, turbulence, ridged multifractal), summed.
Graph summedNoise(int n) {
    static const char* const kTypes[] = {"noise", "fbm", "turbulence", "ridged_multifractal"};
    Graph g;
    GraphBuilder b(g);
    NodeId sum = b.add(kTypes[0]);
    for (int i = 1; i < n; ++i) {
        const NodeId add = b.add("add");
        b.link(sum, "out", add, "a");
        b.link(b.add(kTypes[i % 4]), "out", add, "b");
        sum = add;
    }
    b.link(sum, "out", b.add("output"), "displacement");
    return g;
}

std::size_t stageBytes(const Graph& graph, ProgramKind kind) {
    MaterialRenderer renderer(nullptr, {}, 64);
    Diagnostics diagnostics;
    EXPECT_TRUE(renderer.setGraph(graph, diagnostics));
    const auto source = renderer.source(kind, ProgramVariant{});
    EXPECT_TRUE(source) << source.error().message;
    if (!source) return 0;
    const StageSources& s = source->stages;
    return s.vertex.size() + s.tessControl.size() + s.tessEvaluation.size() + s.fragment.size() + s.compute.size();
}

// A loop statement per fractal octave group, not per node: the count of "for (" in a stage.
int loopsIn(const std::string& text) {
    int n = 0;
    for (std::size_t at = text.find("for ("); at != std::string::npos; at = text.find("for (", at + 1)) ++n;
    return n;
}

class ShaderCostTest : public RenderTest {};

TEST_F(ShaderCostTest, SourceGrowsLinearlyWithTheNodesUpToSixtyFour) {
    for (ProgramKind kind : {ProgramKind::Tessellated, ProgramKind::Pom, ProgramKind::Bake}) {
        const std::size_t four = stageBytes(summedNoise(4), kind), eight = stageBytes(summedNoise(8), kind);
        ASSERT_GT(eight, four) << programName(kind);
        const double perFour = double(eight - four);  // four more nodes, one of each noise type
        for (int n : {16, 32, 64}) {
            const double grown = double(stageBytes(summedNoise(n), kind) - four);
            EXPECT_LE(grown, 1.05 * perFour * (n - 4) / 4.0) << programName(kind) << " at " << n << " nodes";
            RecordProperty(std::string(programName(kind)) + "_bytes_" + std::to_string(n), std::to_string(stageBytes(summedNoise(n), kind)));
        }
    }
}

TEST_F(ShaderCostTest, FractalNodesShareOneLoop) {
    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    Diagnostics diagnostics;
    ASSERT_TRUE(renderer.setGraph(summedNoise(64), diagnostics));
    const auto source = renderer.source(ProgramKind::Tessellated, ProgramVariant{});
    ASSERT_TRUE(source) << source.error().message;
    // The material's value and jet functions (the probes only call them): one loop each, the Perlin
    // batch of all 64 nodes, where each fractal node had a loop of its own before octave groups.
    EXPECT_EQ(loopsIn(renderer.material().code), 2);
}

// relevo render of the 64-noise-node graph in a fresh process with Mesa's shader cache off, so every
// program (tessellated; bake for the framing) really compiles.
TEST_F(ShaderCostTest, SixtyFourNoiseNodesCompileAndDrawInBoundedTime) {
    const auto dir = freshTempDir("shader_cost");
    Preset preset;
    preset.graph = summedNoise(64);
    preset.graph.settings.heightScale = 0.05;
    ASSERT_TRUE(relevo::test::succeeded(savePresetFile(preset, (dir / "noise64.json").string())));
    const auto start = std::chrono::steady_clock::now();
    std::string output;
    const int status = runCommand("MESA_SHADER_CACHE_DISABLE=true RELEVO_PROGRAM_CACHE=off " + shellQuote(RELEVO_BINARY) + " render " +
                                      shellQuote((dir / "noise64.json").string()) + " --variant tess --size 64x48 -o " +
                                      shellQuote((dir / "noise64.png").string()),
                                  output);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(status, 0) << output;
    EXPECT_TRUE(std::filesystem::exists(dir / "noise64.png"));
    RecordProperty("compile_and_draw_64_noise_nodes_s", std::to_string(seconds));
    // A hang guard, not a benchmark (docs/ARCHITECTURE.md, "Bounded shader cost", has the timings):
    // on llvmpipe this takes about 2 s on 2 cores (the tessellated and bake programs) since Perlin
    // batches give the driver one noise body for all 64 nodes — 11 to 40 s with one per node, and
    // without octave groups four fractal nodes did not finish in 300 s. 30 s leaves room for a
    // loaded CI machine, and fails if the code per node comes back.
    EXPECT_LT(seconds, 30.0);
}

}  // namespace
}  // namespace relevo::render_test
