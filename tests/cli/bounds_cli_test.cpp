// relevo bounds, run as a user would: the last line is "hmin hmax", every evaluation lies within it,
// unbounded graphs say inf, and bad input names the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/graph_builder.h"
#include "core/preset.h"
#include "core/surface.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;
using relevo::test::CommandResult;

CommandResult relevo(const std::string& args) { return relevo::test::runShell(std::string(RELEVO_BINARY) + " " + args); }
std::string material(const std::string& name) { return std::string(RELEVO_SOURCE_DIR) + "/materials/" + name; }

// The last non-empty line of the output, as two numbers.
std::pair<double, double> lastLineBounds(const std::string& out) {
    std::istringstream lines(out);
    std::string line, last;
    while (std::getline(lines, line))
        if (!line.empty()) last = line;
    std::istringstream fields(last);
    std::string lo, hi, extra;
    fields >> lo >> hi;
    EXPECT_FALSE(fields >> extra) << "last line: " << last;
    return {std::stod(lo), std::stod(hi)};
}

std::string writePreset(const relevo::Graph& graph, const std::string& name) {
    const fs::path path = fs::temp_directory_path() / name;
    relevo::Preset preset;
    preset.graph = graph;
    std::ofstream(path) << relevo::serializePreset(preset);
    return path.string();
}

TEST(CliBounds, LumpyIsTheNoiseBoundTimesItsAmplitude) {
    const CommandResult r = relevo("bounds " + material("lumpy.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("surface sphere\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("frequency 2 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rate "), std::string::npos) << r.out;
    const auto [lo, hi] = lastLineBounds(r.out);
    EXPECT_EQ(hi, 0.2 * 1.0364);  // amplitude 0.2 times the proven bound of Perlin noise, 17 digits
    EXPECT_EQ(lo, -hi);
    EXPECT_NE(r.out.find("0.20728000000000002"), std::string::npos) << "17 significant digits: " << r.out;
}

TEST(CliBounds, EveryEvaluationOnTheSurfaceLiesWithin) {
    for (const char* surface : {"sphere", "torus"}) {
        const CommandResult r = relevo("bounds " + material("rock.json") + " --surface " + surface);
        ASSERT_EQ(r.exitCode, 0) << r.out;
        EXPECT_NE(r.out.find(std::string("surface ") + surface), std::string::npos);
        const auto [lo, hi] = lastLineBounds(r.out);
        relevo::SurfaceKind kind{};
        ASSERT_TRUE(relevo::parseSurface(surface, kind));
        const fs::path points = fs::temp_directory_path() / "relevo-cli-bounds-points.txt";
        {
            std::ofstream f(points);
            f.precision(17);
            for (int i = 0; i <= 40; ++i)
                for (int j = 0; j <= 40; ++j) {
                    const double u = i / 40.0, v = j / 40.0;
                    const auto p = relevo::evaluateSurface(kind, u, v).position;
                    f << p[0] << " " << p[1] << " " << p[2] << " " << u << " " << v << "\n";
                }
        }
        const CommandResult values = relevo("eval " + material("rock.json") + " --points " + points.string());
        ASSERT_EQ(values.exitCode, 0) << values.out;
        std::istringstream in(values.out);
        int count = 0;
        for (double h; in >> h; ++count) {
            EXPECT_GE(h, lo);
            EXPECT_LE(h, hi);
        }
        EXPECT_EQ(count, 41 * 41);
        fs::remove(points);
    }
}

TEST(CliBounds, DivisionByARangeHoldingZeroIsUnbounded) {
    relevo::Graph g;
    relevo::GraphBuilder b(g);
    const relevo::NodeId split = b.add("split"), divide = b.add("divide");
    b.link(b.add("position"), "out", split, "v");
    b.link(b.constant(1.0), "out", divide, "a").link(split, "x", divide, "b");
    b.link(divide, "out", b.add("output"), "displacement");
    const std::string path = writePreset(g, "relevo-cli-bounds-divide.json");
    const CommandResult r = relevo("bounds " + path + " --surface plane");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const auto [lo, hi] = lastLineBounds(r.out);
    EXPECT_EQ(lo, -INFINITY);
    EXPECT_EQ(hi, INFINITY);
    fs::remove(path);
}

TEST(CliBounds, BadInputAndUsage) {
    EXPECT_EQ(relevo("bounds").exitCode, 2);
    EXPECT_EQ(relevo("bounds " + material("lumpy.json") + " --surface cube").exitCode, 2);
    EXPECT_EQ(relevo("bounds " + material("lumpy.json") + " extra").exitCode, 2);
    const CommandResult help = relevo("bounds --help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("usage: relevo bounds PRESET"), std::string::npos);
    EXPECT_NE(relevo("--help").out.find("bounds"), std::string::npos);

    const CommandResult bad = relevo("bounds " + std::string(RELEVO_SOURCE_DIR) + "/tests/presets/invalid/octaves_out_of_range.json");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.out.find("octaves_out_of_range.json:/nodes/0/params/octaves: error:"), std::string::npos) << bad.out;

    // An image that cannot be read is an error naming the node, like relevo eval's.
    relevo::Graph g;
    relevo::GraphBuilder builder(g);
    const relevo::NodeId image = builder.add("image_height");
    builder.set(image, "path", relevo::ParamValue::makeString("no-such-image.png"));
    builder.link(image, "out", builder.add("output"), "displacement");
    const std::string path = writePreset(g, "relevo-cli-bounds-image.json");
    const CommandResult missing = relevo("bounds " + path);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.out.find("relevo-cli-bounds-image.json"), std::string::npos) << missing.out;
    EXPECT_NE(missing.out.find("no-such-image.png"), std::string::npos) << missing.out;
    fs::remove(path);
}

}  // namespace
