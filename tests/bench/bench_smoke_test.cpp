// relevo-render bench --quick with three frames on the machine's GL (llvmpipe in CI): the CSV, the
// Markdown and the SVG charts must be well formed. Nothing here asserts anything about speed.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/bench/bench.h"
#include "tests/support/files.h"

namespace fs = std::filesystem;

namespace {


std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::stringstream s(line);
    while (std::getline(s, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream s(text);
    for (std::string l; std::getline(s, l);)
        if (!l.empty()) out.push_back(l);
    return out;
}

// Runs the executable once for the whole suite (it is the slow part).
class BenchSmoke : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("relevo-bench-smoke-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        const std::string cmd = std::string("\"") + RELEVO_RENDER_BINARY + "\" bench --table all --quick --frames 3 --warmup 1 --size 64x48" +
                                " --presets \"" + RELEVO_SOURCE_DIR + "/materials\" --out \"" + dir_.string() + "\" 2> \"" +
                                (fs::temp_directory_path() / ("relevo-bench-smoke-" + std::to_string(::getpid()) + ".log")).string() + "\"";
        status_ = std::system(cmd.c_str());
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    static inline fs::path dir_;
    static inline int status_ = -1;
};

TEST_F(BenchSmoke, ExitsZero) { EXPECT_EQ(status_, 0); }

TEST_F(BenchSmoke, CsvHasOneWellFormedRowPerCase) {
    const std::vector<std::string> rows = lines(relevo::test::readBytes(dir_ / "results.csv"));
    ASSERT_FALSE(rows.empty());
    const std::vector<std::string> header = splitCsv(rows[0]);
    EXPECT_EQ(rows[0] + "\n", relevo::bench::csvHeader());
    // --quick: Table 1 = 2 maps × 3 surfaces × 2 variants; Table 2 = 3 materials × 3 surfaces × {1, 10};
    // the adaptive table = 3 materials on the sphere × {1, 100} × {uniform, adaptive}; the normals
    // table = 3 materials on the sphere × {differences, analytic}.
    ASSERT_EQ(rows.size(), 1u + 12u + 18u + 12u + 6u);
    const std::set<std::string> text{"name", "surface", "variant", "mode", "normals"};
    const std::set<std::string> optional{"fragment_invocations", "fragments_per_covered_pixel", "thesis_fps", "psnr_db",
                                         "normal_error_median_deg", "normal_error_p95_deg", "normal_error_max_deg"};
    const auto column = [&](const char* name) {
        return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    int table1 = 0, table2 = 0, adaptive = 0, normals = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::vector<std::string> cells = splitCsv(rows[i]);
        ASSERT_EQ(cells.size(), header.size()) << rows[i];
        for (std::size_t c = 0; c < cells.size(); ++c) {
            if (text.count(header[c])) {
                EXPECT_FALSE(cells[c].empty()) << header[c];
                continue;
            }
            if (cells[c].empty() && optional.count(header[c])) continue;
            char* end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            EXPECT_TRUE(end && *end == '\0' && !cells[c].empty()) << header[c] << " = '" << cells[c] << "'";
            EXPECT_TRUE(std::isfinite(v) && v >= 0) << header[c] << " = " << cells[c];
        }
        EXPECT_EQ(cells[11], "3");  // frames
        if (cells[0] == "3") {
            ++adaptive;
            EXPECT_TRUE(cells[column("mode")] == "uniform" || cells[column("mode")] == "adaptive") << rows[i];
            EXPECT_FALSE(cells[column("psnr_db")].empty()) << "every adaptive-table case is compared with its reference";
            EXPECT_EQ(cells[column("normal_error_median_deg")].empty(), cells[column("instances")] != "1")
                << "single instances are compared with the true surface";
            continue;
        }
        if (cells[0] == "4") {
            ++normals;
            EXPECT_TRUE(cells[column("normals")] == "differences" || cells[column("normals")] == "analytic") << rows[i];
            const double median = std::strtod(cells[column("normal_error_median_deg")].c_str(), nullptr);
            const double p95 = std::strtod(cells[column("normal_error_p95_deg")].c_str(), nullptr);
            const double max = std::strtod(cells[column("normal_error_max_deg")].c_str(), nullptr);
            EXPECT_FALSE(cells[column("normal_error_max_deg")].empty()) << "every normals case is compared: " << rows[i];
            EXPECT_LE(median, p95) << rows[i];
            EXPECT_LE(p95, max) << rows[i];
            continue;
        }
        (cells[0] == "1" ? table1 : table2)++;
        EXPECT_EQ(cells[column("thesis_fps")].empty(), false) << "every quick case of Tables 1 and 2 has a thesis figure";
        EXPECT_EQ(cells[column("mode")], "uniform") << "Tables 1 and 2 measure the thesis's mode";
    }
    EXPECT_EQ(table1, 12);
    EXPECT_EQ(table2, 18);
    EXPECT_EQ(adaptive, 12);
    EXPECT_EQ(normals, 6);
}

TEST_F(BenchSmoke, SamplesCsvHasEveryTimedFrameOfEveryCase) {
    const std::vector<std::string> rows = lines(relevo::test::readBytes(dir_ / "samples.csv"));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0], "case,frame,gpu_ms");
    ASSERT_EQ(rows.size(), 1u + 48u * 3u);  // 48 cases × 3 frames
    std::set<std::string> cases;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::vector<std::string> cells = splitCsv(rows[i]);
        ASSERT_EQ(cells.size(), 3u) << rows[i];
        cases.insert(cells[0]);
        EXPECT_TRUE(relevo::bench::caseMatches(cells[0], "table")) << cells[0];
        EXPECT_TRUE(std::isfinite(std::strtod(cells[2].c_str(), nullptr))) << rows[i];
    }
    EXPECT_EQ(cases.size(), 48u);
    EXPECT_EQ(cases.count("table 2 ridge torus tess level 64 x10"), 1u);
    EXPECT_EQ(cases.count("table adaptive ridge sphere tess adaptive x100"), 1u);
    EXPECT_EQ(cases.count("table normals ridge sphere tess analytic x1"), 1u);
}

// Table 2's ridge case with 10000 instances on a surface, as the benchmark fills it in.
relevo::bench::CaseResult ridgeTimesTenThousand(const std::string& surface) {
    relevo::bench::CaseResult r;
    r.table = 2;
    r.name = "ridge";
    r.surface = surface;
    r.variant = "tess";
    r.tessLevel = 64;
    r.instances = 10000;
    return r;
}

TEST(BenchMatch, SelectsCasesByWholeWordsOfTheirLabel) {
    const std::string label = "table 2 ridge sphere tess level 64 x10000";
    EXPECT_TRUE(relevo::bench::caseMatches(label, ""));
    EXPECT_TRUE(relevo::bench::caseMatches(label, "ridge x10000"));
    EXPECT_TRUE(relevo::bench::caseMatches(label, "  x10000   sphere "));
    EXPECT_FALSE(relevo::bench::caseMatches(label, "ridge x1000"));  // words, not substrings
    EXPECT_FALSE(relevo::bench::caseMatches(label, "marble"));
    EXPECT_EQ(relevo::bench::caseLabel(ridgeTimesTenThousand("sphere")), label);
}

TEST(BenchMatch, OnlyTheMatchedCasesRun) {
    const fs::path dir = fs::temp_directory_path() / ("relevo-bench-match-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string cmd = std::string("\"") + RELEVO_RENDER_BINARY + "\" bench --table 2 --quick --frames 2 --warmup 1 --size 32x24" +
                            " --match \"ridge x10\" --presets \"" + RELEVO_SOURCE_DIR + "/materials\" --out \"" + dir.string() + "\" 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::vector<std::string> rows = lines(relevo::test::readBytes(dir / "results.csv"));
    ASSERT_EQ(rows.size(), 1u + 3u);  // ridge × {sphere, cylinder, torus} at N = 10
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::vector<std::string> cells = splitCsv(rows[i]);
        EXPECT_EQ(cells[1], "ridge");
        EXPECT_EQ(cells[6], "10");  // instances
    }
    fs::remove_all(dir);
}

TEST_F(BenchSmoke, MarkdownHasTheThesisColumns) {
    const std::string md = relevo::test::readBytes(dir_ / "results.md");
    for (const char* s : {"thesis tess", "thesis POM", "tess/POM", "thesis tess/POM", "thesis lumpy", "thesis marble", "thesis ridge",
                          "GL_RENDERER", "Instance layout", "| tiles 128² | sphere |", "2327.6", "| 10 | torus |"})
        EXPECT_NE(md.find(s), std::string::npos) << s;
}

TEST_F(BenchSmoke, ChartsAreSvg) {
    for (const char* name : {"figure18.svg", "figure19.svg", "figure20.svg"}) {
        std::string svg = relevo::test::readBytes(dir_ / name);
        ASSERT_FALSE(svg.empty()) << name;
        while (!svg.empty() && std::isspace(static_cast<unsigned char>(svg.back()))) svg.pop_back();
        EXPECT_EQ(svg.rfind("<svg", 0), 0u) << name;
        EXPECT_TRUE(svg.ends_with("</svg>")) << name;
        EXPECT_NE(svg.find("<rect"), std::string::npos) << name;
    }
}

TEST_F(BenchSmoke, NoTemporaryFilesLeft) {
    for (const auto& e : fs::directory_iterator(dir_)) {
        const std::string n = e.path().filename().string();
        EXPECT_TRUE(n == "results.csv" || n == "results.md" || n == "samples.csv" || n == "fidelity.csv" || n.ends_with(".svg")) << n;
    }
}

// The fidelity check of the adaptive table: ridge on the plane head-on and at 30°, the thesis's
// tessellation, adaptive tessellation and POM, each with finite normal errors over compared pixels.
TEST_F(BenchSmoke, FidelityCsvComparesEachVariantAtBothViews) {
    const std::vector<std::string> rows = lines(relevo::test::readBytes(dir_ / "fidelity.csv"));
    ASSERT_EQ(rows.size(), 1u + 6u);
    EXPECT_EQ(rows[0], "name,surface,elevation_deg,variant,mode,normal_error_median_deg,normal_error_p95_deg,pixels_compared");
    std::set<std::string> seen;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::vector<std::string> cells = splitCsv(rows[i]);
        ASSERT_EQ(cells.size(), 8u) << rows[i];
        seen.insert(cells[2] + " " + cells[3] + " " + cells[4]);
        for (std::size_t c : {5u, 6u}) {
            const double v = std::strtod(cells[c].c_str(), nullptr);
            EXPECT_TRUE(std::isfinite(v) && v >= 0 && v <= 180) << rows[i];
        }
        EXPECT_GT(std::stoi(cells[7]), 0) << rows[i];
    }
    EXPECT_EQ(seen.size(), 6u);
}

TEST(BenchFormat, Percentiles) {
    EXPECT_DOUBLE_EQ(relevo::bench::percentile({3, 1, 2}, 50), 2.0);
    EXPECT_DOUBLE_EQ(relevo::bench::percentile({1, 2, 3, 4, 5}, 0), 1.0);
    EXPECT_DOUBLE_EQ(relevo::bench::percentile({1, 2, 3, 4, 5}, 100), 5.0);
    EXPECT_DOUBLE_EQ(relevo::bench::percentile({0, 10}, 5), 0.5);
    EXPECT_DOUBLE_EQ(relevo::bench::percentile({}, 50), 0.0);
}

TEST(BenchFormat, InstanceGridAndThesisTable) {
    EXPECT_EQ(relevo::bench::instanceGridSide(1), 1);
    EXPECT_EQ(relevo::bench::instanceGridSide(10), 4);
    EXPECT_EQ(relevo::bench::instanceGridSide(100), 10);
    EXPECT_EQ(relevo::bench::instanceGridSide(10000), 100);
    EXPECT_DOUBLE_EQ(*relevo::bench::thesisFps(1, "noise", "torus", "pom", 1), 785.809);
    EXPECT_DOUBLE_EQ(*relevo::bench::thesisFps(2, "ridge", "cylinder", "tess", 10000), 0.552);
    EXPECT_FALSE(relevo::bench::thesisFps(2, "ridge", "cylinder", "pom", 1).has_value());
}

TEST(BenchFormat, CsvRowMatchesHeader) {
    relevo::bench::CaseResult r;
    r.name = "tiles";
    r.surface = "sphere";
    r.variant = "tess";
    const std::string row = relevo::bench::csvRow(r, {});
    EXPECT_EQ(splitCsv(row.substr(0, row.size() - 1)).size(), splitCsv(relevo::bench::csvHeader().substr(0, relevo::bench::csvHeader().size() - 1)).size());
}

}  // namespace

TEST(BenchMerge, ResultsCsvRoundTripsAndALaterRunReplacesACase) {
    relevo::bench::BenchEnvironment env;
    env.width = 800;
    env.height = 600;
    relevo::bench::CaseResult a = ridgeTimesTenThousand("torus");
    a.drawsPerFrame = 10;
    a.frames = 12;
    a.gpuMsMedian = 1075.8238;
    a.gpuMsP5 = 1070.5;
    a.gpuMsP95 = 1080.25;
    a.wallFps = 0.929;
    a.trianglesPerFrame = 81920000;
    a.fragmentInvocations = 75419;
    a.coveredPixels = 52816;
    a.cameraDistance = 683.497;
    a.thesisFps = relevo::bench::thesisFps(2, "ridge", "torus", "tess", 10000);
    relevo::bench::CaseResult b = a;
    b.surface = "sphere";
    std::array<int, 2> size{};
    const auto parsed = relevo::bench::parseResultsCsv(relevo::bench::csvHeader() + csvRow(a, env) + csvRow(b, env), size);
    ASSERT_TRUE(parsed) << parsed.error().message;
    ASSERT_EQ(parsed->size(), 2u);
    EXPECT_EQ(size, (std::array<int, 2>{800, 600}));
    EXPECT_EQ(csvRow((*parsed)[0], env), csvRow(a, env));  // every column survives
    EXPECT_EQ((*parsed)[0].drawsPerFrame, 10);
    ASSERT_TRUE((*parsed)[0].thesisFps);  // looked up again, not read
    EXPECT_FALSE((*parsed)[1].thesisFps == std::nullopt);
    relevo::bench::CaseResult newer = a;
    newer.gpuMsMedian = 1000.0;
    const auto merged = relevo::bench::mergeResults({*parsed, {newer}});
    ASSERT_EQ(merged.size(), 2u);
    EXPECT_DOUBLE_EQ(merged[0].gpuMsMedian, 1000.0);
    EXPECT_EQ(merged[1].surface, "sphere");
}

TEST(BenchMerge, ABadResultsCsvNamesTheLineAndColumn) {
    relevo::bench::BenchEnvironment env;
    env.width = 800;
    env.height = 600;
    relevo::bench::CaseResult a;
    a.name = "tiles";
    a.surface = "sphere";
    a.variant = "pom";
    std::string row = csvRow(a, env);
    std::array<int, 2> size{};
    const auto noColumn = relevo::bench::parseResultsCsv("table,name\n1,x\n", size);
    ASSERT_FALSE(noColumn);
    EXPECT_NE(noColumn.error().message.find("line 1: no column"), std::string::npos) << noColumn.error().message;
    const std::string bad = row.replace(row.find(",800,"), 5, ",wide,");
    const auto badWidth = relevo::bench::parseResultsCsv(relevo::bench::csvHeader() + csvRow(a, env) + bad, size);
    ASSERT_FALSE(badWidth);
    EXPECT_EQ(badWidth.error().message, "line 3: bad width");
    env.width = 640;
    const auto otherSize =
        relevo::bench::parseResultsCsv(relevo::bench::csvHeader() + csvRow(a, env) + row.replace(row.find(",wide,"), 6, ",800,"), size);
    ASSERT_FALSE(otherSize);
    EXPECT_NE(otherSize.error().message.find("frame size"), std::string::npos) << otherSize.error().message;
}

// Issue #13 item 7: the editor table writes editor.csv with the measures the issue names (a quick,
// smoke-size run: the numbers are not for publishing).
TEST(BenchEditor, EditorCsvHasTheNamedMeasures) {
    const fs::path dir = fs::temp_directory_path() / ("relevo-bench-editor-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string cmd = std::string("\"") + RELEVO_RENDER_BINARY + "\" bench --table editor --quick --size 48x36" +
                            " --presets \"" + RELEVO_SOURCE_DIR + "/materials\" --out \"" + dir.string() + "\" >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::vector<std::string> rows = lines(relevo::test::readBytes(dir / "editor.csv"));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0], "measure,median_ms,min_ms,max_ms");
    std::map<std::string, std::vector<std::string>> byMeasure;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::vector<std::string> cells = splitCsv(rows[i]);
        ASSERT_EQ(cells.size(), 4u) << rows[i];
        byMeasure[cells[0]] = cells;
    }
    for (const char* m : {"structural_first_frame", "structural_specialised", "parameter_frame", "codegen_200", "compile_64_noise",
                          "node_previews_200", "frame_lumpy_interpreted", "frame_marble_specialised", "frame_ridge_interpreted"}) {
        ASSERT_TRUE(byMeasure.count(m)) << m;
        const double median = std::stod(byMeasure[m][1]), lo = std::stod(byMeasure[m][2]), hi = std::stod(byMeasure[m][3]);
        EXPECT_GT(median, 0.0) << m;
        EXPECT_LE(lo, median) << m;
        EXPECT_LE(median, hi) << m;
    }
    fs::remove_all(dir);
}
