// The relevo command line, run as a user would: outputs, exit codes, and errors that name the place.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/perlin.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;

using CommandRun = relevo::test::CommandResult;

CommandRun relevo(const std::string& args) { return relevo::test::runShell(std::string(RELEVO_BINARY) + " " + args); }

std::string material(const std::string& name) { return std::string(RELEVO_SOURCE_DIR) + "/materials/" + name; }
std::string invalid(const std::string& name) { return std::string(RELEVO_SOURCE_DIR) + "/tests/presets/invalid/" + name; }

TEST(Cli, HelpListsCommands) {
    const CommandRun r = relevo("--help");
    EXPECT_EQ(r.exitCode, 0);
    for (const char* c : {"validate", "eval", "format"}) EXPECT_NE(r.out.find(c), std::string::npos) << c;
    const CommandRun v = relevo("validate --help");
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_NE(v.out.find("usage: relevo validate PRESET"), std::string::npos);
}

TEST(Cli, BadUsageExitsTwo) {
    EXPECT_EQ(relevo("frobnicate").exitCode, 2);
    EXPECT_EQ(relevo("validate").exitCode, 2);
    EXPECT_EQ(relevo("eval " + material("lumpy.json") + " --at 1,2").exitCode, 2);
    EXPECT_EQ(relevo("eval " + material("lumpy.json")).exitCode, 2);
    EXPECT_EQ(relevo("validate " + material("lumpy.json") + " --bogus").exitCode, 2);
}

TEST(Cli, ValidateGoodAndBad) {
    const CommandRun ok = relevo("validate " + material("marble.json"));
    EXPECT_EQ(ok.exitCode, 0) << ok.out;
    const CommandRun bad = relevo("validate " + invalid("octaves_out_of_range.json"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.out.find("octaves_out_of_range.json:/nodes/0/params/octaves: error: expected integer in [1, 16], got 40"),
              std::string::npos)
        << bad.out;
    const CommandRun cycle = relevo("validate " + invalid("cycle.json"));
    EXPECT_EQ(cycle.exitCode, 1);
    EXPECT_NE(cycle.out.find("cycle through nodes 1 → 2 → 1"), std::string::npos);
    EXPECT_EQ(relevo("validate /nonexistent.json").exitCode, 1);
}

TEST(Cli, EvalAtAPoint) {
    // perlin.json is noise(p): at (3.14, 42, 7) the reference value, printed with 17 digits.
    const CommandRun r = relevo("eval " + material("perlin.json") + " --at 3.14,42,7");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NEAR(std::stod(r.out), 0.13691995878400012, 1e-16);
}

TEST(Cli, EvalPointsFile) {
    const fs::path f = fs::temp_directory_path() / "relevo-cli-points.txt";
    std::ofstream(f) << "# x y z [u v]\n3.14 42 7\n\n0.5 0.25 0.125 0.1 0.9\n";
    const CommandRun r = relevo("eval " + material("perlin.json") + " --points " + f.string());
    EXPECT_EQ(r.exitCode, 0) << r.out;
    double a = 0, b = 0;
    ASSERT_EQ(std::sscanf(r.out.c_str(), "%lf\n%lf", &a, &b), 2);
    EXPECT_NEAR(a, 0.13691995878400012, 1e-16);
    EXPECT_NEAR(b, relevo::perlinNoise(0.5, 0.25, 0.125), 1e-16);
    std::ofstream(f) << "1 2 3\n1 2 oops\n";
    const CommandRun bad = relevo("eval " + material("perlin.json") + " --points " + f.string());
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.out.find(f.string() + ":2: error"), std::string::npos) << bad.out;
    fs::remove(f);
}

// The numbers on one line of output.
std::vector<double> numbersOf(const std::string& line) {
    std::istringstream in(line);
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}

std::vector<std::string> linesOf(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

TEST(Cli, EvalGradientPrintsTheValueAndItsPartials) {
    // perlin.json is noise(p): its partials are perlinNoiseGradient's.
    const CommandRun r = relevo("eval " + material("perlin.json") + " --at 3.14,42,7 --gradient");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    ASSERT_EQ(linesOf(r.out).size(), 1u) << r.out;
    const std::vector<double> v = numbersOf(r.out);
    ASSERT_EQ(v.size(), 4u) << r.out;
    EXPECT_NEAR(v[0], 0.13691995878400012, 1e-16);
    const auto g = relevo::perlinNoiseGradient(3.14, 42, 7);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(v[i + 1], g[i], 1e-15 * (1 + std::abs(g[i])));

    // With --uv: dh/du and dh/dv too (0 here: the graph does not read uv).
    const CommandRun uv = relevo("eval " + material("perlin.json") + " --at 3.14,42,7 --uv 0.25,0.5 --gradient");
    ASSERT_EQ(uv.exitCode, 0) << uv.out;
    const std::vector<double> w = numbersOf(uv.out);
    ASSERT_EQ(w.size(), 6u) << uv.out;
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(w[i], v[i]);
    EXPECT_EQ(w[4], 0.0);
    EXPECT_EQ(w[5], 0.0);
}

TEST(Cli, EvalGradientOfAPointsFileIsOneLinePerPoint) {
    const fs::path f = fs::temp_directory_path() / "relevo-cli-gradient-points.txt";
    std::ofstream(f) << "# x y z [u v]\n3.14 42 7\n\n0.5 0.25 0.125 0.1 0.9\n1 2 3\n";
    const CommandRun r = relevo("eval " + material("perlin.json") + " --points " + f.string() + " --gradient");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const auto lines = linesOf(r.out);
    ASSERT_EQ(lines.size(), 3u) << r.out;
    EXPECT_EQ(numbersOf(lines[0]).size(), 4u);
    EXPECT_EQ(numbersOf(lines[1]).size(), 6u);  // the 5-column line gives uv
    EXPECT_EQ(numbersOf(lines[2]).size(), 4u);
    EXPECT_NEAR(numbersOf(lines[1])[0], relevo::perlinNoise(0.5, 0.25, 0.125), 1e-16);
    fs::remove(f);
}

// --gpu --gradient prints the same line from the GPU's jets (float32): ridge (fractal octaves) and
// waves (sin, multiply, a split of the position); no shipped preset reads uv, so those partials are 0
// on both (every node type's uv derivatives are compared in tests/render/gpu_jet_test.cpp).
TEST(Cli, EvalGradientOnTheGpuMatchesTheCpu) {
    for (const char* preset : {"ridge.json", "waves.json"}) {
        const std::string at = " --at 0.3,-0.5,0.81 --uv 0.4,0.7 --gradient";
        const CommandRun cpu = relevo("eval " + material(preset) + at);
        const CommandRun gpu = relevo("eval " + material(preset) + at + " --gpu");
        ASSERT_EQ(cpu.exitCode, 0) << cpu.out;
        ASSERT_EQ(gpu.exitCode, 0) << gpu.out;
        const std::vector<double> want = numbersOf(cpu.out), got = numbersOf(gpu.out);
        ASSERT_EQ(want.size(), 6u) << cpu.out;
        ASSERT_EQ(got.size(), 6u) << gpu.out;
        double scale = 1.0;
        for (double w : want) scale = std::max(scale, std::abs(w));
        for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-3 * scale) << preset << " column " << i;
    }
}

TEST(Cli, FormatKeepsCanonicalFilesIdentical) {
    const fs::path out = fs::temp_directory_path() / "relevo-cli-format.json";
    ASSERT_EQ(relevo("format " + material("rock.json") + " -o " + out.string()).exitCode, 0);
    std::ifstream a(material("rock.json")), b(out);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
    fs::remove(out);
}

TEST(Cli, NodesReferenceIsTheLibrarysOwnOutput) {
    const CommandRun r = relevo("nodes --markdown");
    ASSERT_EQ(r.exitCode, 0);
    std::ifstream doc(std::string(RELEVO_SOURCE_DIR) + "/docs/NODES.md");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(doc), {}), r.out)
        << "docs/NODES.md is stale: regenerate it with relevo nodes --markdown > docs/NODES.md";
    EXPECT_NE(r.out.find("### `ridged_multifractal`"), std::string::npos);
}

TEST(Cli, BrokenPresetsNeverChangeTheFile) {
    for (const char* name : {"truncated.json", "not_utf8.json", "deep_nesting.json"}) {
        std::ifstream before(invalid(name), std::ios::binary);
        const std::string text(std::istreambuf_iterator<char>(before), {});
        const CommandRun r = relevo("format " + invalid(name));
        EXPECT_EQ(r.exitCode, 1) << name;
        std::ifstream after(invalid(name), std::ios::binary);
        EXPECT_EQ(std::string(std::istreambuf_iterator<char>(after), {}), text) << name;
    }
}

}  // namespace
