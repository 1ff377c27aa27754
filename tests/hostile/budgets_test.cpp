// Budgets for every input (issue #18 items 1 and 2), checked before any work through the built
// `relevo`: the points file of `eval --points` (size and number of points), the bake size, the graph
// cost that validation refuses (core/graph_cost.h; the corpus's cost_*.json go through every command
// in hostile_test.cpp too), and inputs that are not regular files (FIFOs, devices), which must be
// refused without blocking. Each refusal: exit code, a message naming the file and the place, quickly.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "core/limits.h"
#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;
using relevo::test::CommandResult;

struct TimedRun {
    CommandResult result;
    double seconds = 0;
};

// Under `timeout`, so an input that blocks fails the test (exit 124) instead of hanging the suite.
TimedRun relevo(const std::string& args) {
    const auto start = std::chrono::steady_clock::now();
    TimedRun r{relevo::test::runShell("timeout 60 " + std::string(RELEVO_BINARY) + " " + args), 0};
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

// Generous for sanitizer builds; the point is "before the work", which would take minutes.
constexpr double kQuick = 20.0;

fs::path scratchDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("relevo-budgets-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string constantPreset(const fs::path& dir) {
    const fs::path p = dir / "constant.json";
    relevo::test::writeBytes(p, R"({"format": "relevo-material", "version": 1,
  "nodes": [{"id": 1, "type": "constant", "params": {"value": 0.5}}, {"id": 2, "type": "output"}],
  "links": [{"from": {"node": 1, "pin": "out"}, "to": {"node": 2, "pin": "displacement"}}]})");
    return p.string();
}

TEST(Budgets, APointsFileOverItsSizeLimitIsRefusedBeforeItIsRead) {
    const fs::path dir = scratchDir("points-size");
    const fs::path points = dir / "points.txt";
    // Sparse: a file just over the limit costs no disk, and reading it whole would cost its size.
    relevo::test::writeBytes(points, "0 0 0\n");
    fs::resize_file(points, relevo::limits::kPointsFileBytes + 1);
    const TimedRun r = relevo("eval " + constantPreset(dir) + " --points " + points.string());
    EXPECT_EQ(r.result.exitCode, 1) << r.result.out;
    EXPECT_NE(r.result.out.find(points.string()), std::string::npos) << r.result.out;
    EXPECT_NE(r.result.out.find("larger than the limit of " + std::to_string(relevo::limits::kPointsFileBytes) + " bytes"),
              std::string::npos)
        << r.result.out;
    EXPECT_LT(r.seconds, kQuick);
    fs::remove_all(dir);
}

TEST(Budgets, MorePointsThanTheLimitAreRefusedAtTheLineThatPassesIt) {
    const fs::path dir = scratchDir("points-count");
    const fs::path points = dir / "points.txt";
    std::string text;
    const std::size_t n = relevo::limits::kEvalPoints + 1;
    text.reserve(n * 6 + 16);
    text += "# one comment line first, so the line number is not the point number\n";
    for (std::size_t i = 0; i < n; ++i) text += "1 2 3\n";
    relevo::test::writeBytes(points, text);
    const TimedRun r = relevo("eval " + constantPreset(dir) + " --points " + points.string());
    EXPECT_EQ(r.result.exitCode, 1) << r.result.out.substr(0, 400);
    EXPECT_NE(r.result.out.find(points.string() + ":" + std::to_string(n + 1) + ": error: more than " +
                                std::to_string(relevo::limits::kEvalPoints) + " points"),
              std::string::npos)
        << r.result.out.substr(0, 400);
    EXPECT_EQ(r.result.out.find("0.5"), std::string::npos) << "no value may be printed before the refusal";
    EXPECT_LT(r.seconds, kQuick);
    fs::remove_all(dir);
}

TEST(Budgets, PointsFilesKeepTheirSyntax) {
    const fs::path dir = scratchDir("points-syntax");
    const fs::path points = dir / "points.txt";
    relevo::test::writeBytes(points, "  +1.5\t-2e-1 3 # a comment\n\n0 0 0 0.25 0.75\r\n");
    const TimedRun ok = relevo("eval " + constantPreset(dir) + " --points " + points.string());
    EXPECT_EQ(ok.result.exitCode, 0) << ok.result.out;
    EXPECT_EQ(ok.result.out, "0.5\n0.5\n") << ok.result.out;
    relevo::test::writeBytes(points, "0 0 0\n1 2 nan\n");
    const TimedRun bad = relevo("eval " + constantPreset(dir) + " --points " + points.string());
    EXPECT_EQ(bad.result.exitCode, 1) << bad.result.out;
    EXPECT_NE(bad.result.out.find(points.string() + ":2: error: expected 'x y z' or 'x y z u v'"), std::string::npos) << bad.result.out;
    fs::remove_all(dir);
}

TEST(Budgets, BakesAboveTheBakeSizeAreRefusedBeforeTheGpuStarts) {
    const fs::path dir = scratchDir("bake-size");
    const std::string over = std::to_string(relevo::limits::kBakeSize + 1);
    const TimedRun bake = relevo("bake " + constantPreset(dir) + " -o " + (dir / "h.png").string() + " --size " + over);
    EXPECT_EQ(bake.result.exitCode, 2) << bake.result.out;
    EXPECT_NE(bake.result.out.find("--size expects an integer in [1, " + std::to_string(relevo::limits::kBakeSize) + "], got '" + over + "'"),
              std::string::npos)
        << bake.result.out;
    const TimedRun render = relevo("render " + constantPreset(dir) + " -o " + (dir / "r.png").string() + " --bake-size " + over);
    EXPECT_EQ(render.result.exitCode, 2) << render.result.out;
    EXPECT_NE(render.result.out.find("--bake-size expects an integer in [16, " + std::to_string(relevo::limits::kBakeSize) + "]"),
              std::string::npos)
        << render.result.out;
    EXPECT_FALSE(fs::exists(dir / "h.png"));
    EXPECT_FALSE(fs::exists(dir / "r.png"));
    EXPECT_LT(bake.seconds + render.seconds, kQuick);
    fs::remove_all(dir);
}

// The corpus's costly graphs (valid in every other way): refused by validate with the count and the
// limit, and by render before any compile.
TEST(Budgets, GraphsAboveTheCostLimitsAreRefusedWithTheirCost) {
    const fs::path corpus(RELEVO_HOSTILE_DIR);
    const struct {
        const char* file;
        std::string expected;
    } cases[] = {
        {"cost_fbm16_x256.json", "4096 noise evaluations per sample (limit " + std::to_string(relevo::limits::kNoiseEvaluationsPerSample)},
        {"cost_ridged_max_x64.json", "1024 noise evaluations per sample"},
        {"cost_fbm16_x1023.json", "the output depends on 2046 nodes (limit " + std::to_string(relevo::limits::kNodesPerSample) + ")"},
        {"cost_transform_x2046.json", "the output depends on 2048 nodes"},
    };
    for (const auto& c : cases) {
        const std::string file = (corpus / c.file).string();
        for (const std::string& command : {"validate " + file, "render " + file + " -o " + (fs::temp_directory_path() / "relevo-budgets-never.png").string()}) {
            const TimedRun r = relevo(command);
            EXPECT_EQ(r.result.exitCode, 1) << command << "\n" << r.result.out.substr(0, 600);
            EXPECT_NE(r.result.out.find(file + ":/nodes: error: the graph is too costly to draw: " + c.expected), std::string::npos)
                << command << "\n" << r.result.out.substr(0, 600);
            EXPECT_LT(r.seconds, kQuick) << command;
        }
    }
    EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "relevo-budgets-never.png"));
}

// A FIFO with no writer blocked `validate`, `render` and `eval --points` forever; a character device
// (/dev/zero) would be read without end. Both are refused at open, before a byte is read.
TEST(Budgets, FifosAndDevicesAreRefusedAsInputsWithoutBlocking) {
    const fs::path dir = scratchDir("fifo");
    const fs::path fifo = dir / "preset.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const std::string preset = constantPreset(dir);
    const struct {
        std::string args, path, kind;
    } cases[] = {
        {"validate " + fifo.string(), fifo.string(), "a FIFO"},
        {"render " + fifo.string() + " -o " + (dir / "out.png").string(), fifo.string(), "a FIFO"},
        {"eval " + preset + " --points " + fifo.string(), fifo.string(), "a FIFO"},
        {"validate /dev/zero", "/dev/zero", "a character device"},
        {"eval " + preset + " --points /dev/zero", "/dev/zero", "a character device"},
    };
    for (const auto& c : cases) {
        const TimedRun r = relevo(c.args);
        EXPECT_EQ(r.result.exitCode, 1) << c.args << "\n" << r.result.out;
        // Presets print as diagnostics ("PATH: error: …"), the points file as "PATH: …".
        const bool located = r.result.out.find(c.path + ": error: it is " + c.kind + ", not a regular file") != std::string::npos ||
                             r.result.out.find(c.path + ": it is " + c.kind + ", not a regular file") != std::string::npos;
        EXPECT_TRUE(located) << c.args << "\n" << r.result.out;
        EXPECT_LT(r.seconds, kQuick) << c.args;
    }
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    fs::remove_all(dir);
}

}  // namespace
