// The benchmark behind `relevo bench` and `relevo-render bench`: the thesis's Tables 1 and 2 measured
// headless through EGL (GL_TIME_ELAPSED per frame, pipeline statistics, covered pixels), written as
// CSV, Markdown and SVG charts. GL, core and the renderer only: no image library, no window.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/glsl_generator.h"
#include "core/instances.h"

namespace relevo::bench {

struct BenchOptions {
    std::vector<std::string> merge;  // instead of measuring: merge these results.csv files into outDir
    bool table1 = true;
    bool table2 = true;
    bool tableAdaptive = false;   // the thesis's uniform mode against adaptive tessellation (kAdaptiveTable)
    bool tableNormals = false;    // finite-difference against analytic normals: frame time and error (kNormalsTable)
    int frames = 300;             // timed frames per case (≥ 1)
    int warmupFrames = 30;        // untimed frames before them
    double caseSeconds = 0.0;     // > 0: a case stops timing after this long (with ≥ 10 frames);
                                  // the CSV's frames column says how many were timed
    int width = 800, height = 600;
    std::string outDir = "bench-results";
    std::string presetsDir;       // holds bench/*.json (Table 1) and lumpy/marble/ridge.json (Table 2)
    bool quick = false;           // CI subset: the two 128² maps, instance counts {1, 10}
    int instancesPerDraw = 0;     // Table 2: split a frame's instances into draws of this many (0: one draw)
    std::string match;            // only cases whose label has every word of this (caseLabel)
    NoiseLookup noiseLookup = kDefaultNoiseLookup;  // where the noise reads Perlin's permutation (same values)
    bool interpreted = false;     // draw through the graph interpreter instead of the generated programs
    std::string commandLine;      // echoed into results.md
};

// Table 2's instance layout (shaders/lib/instances.glsl): a k×k grid, k = ceil(sqrt(N)), in the
// world xy-plane, centred on the origin, kInstanceSpacing apart; instance i at cell (i mod k, i div k).
inline constexpr double kInstanceSpacing = 3.0;
using relevo::instanceGridSide;  // core/instances.h

// The adaptive table's number in CaseResult::table and results.csv ("table adaptive" in labels).
inline constexpr int kAdaptiveTable = 3;
inline constexpr int kNormalsTable = 4;

// One measured case: a variant of one map or material on one surface.
struct CaseResult;
// "table 2 ridge sphere tess level 64 x10000": the progress line's words, which --match selects by.
std::string caseLabel(const CaseResult& r);
// Whether every whitespace-separated word of match is a word of label (an empty match selects all).
bool caseMatches(const std::string& label, const std::string& match);

struct CaseResult {
    int table = 1;
    std::string name;        // map (Table 1) or material (Table 2)
    std::string mode = "uniform";  // uniform (the thesis: one patch, level tessLevel) or adaptive
    int mapSize = 0;         // Table 1: bake size; Table 2: 0
    std::string surface;     // sphere, cylinder, torus
    std::string variant;     // tess or pom
    int tessLevel = 64;
    int instances = 1;
    int drawsPerFrame = 1;   // instanced draw calls a frame takes (--instances-per-draw)
    int frames = 0;          // timed frames
    int rejectedSamples = 0; // timer results discarded as implausible (llvmpipe scene-start bug)
    double gpuMsMedian = 0, gpuMsP5 = 0, gpuMsP95 = 0;
    double wallFps = 0;
    std::uint64_t trianglesPerFrame = 0;
    std::optional<std::uint64_t> fragmentInvocations;  // GL_ARB_pipeline_statistics_query
    std::uint64_t coveredPixels = 0;                     // depth != clear after one frame
    double cameraDistance = 0;
    std::optional<double> thesisFps;
    // Adaptive table: the frame against a reference render of the same view at the densest
    // tessellation (adaptive, 1 pixel per edge, no detail cap), and the shaded normals against the
    // CPU's true surface (single instances only).
    std::optional<double> psnrDb;
    std::optional<double> normalErrorMedianDeg;
    // Normals table: how the per-pixel normals are computed (differences, analytic) and their error
    // against the CPU's exact normal at the point each pixel shaded (median above, p95, max).
    std::string normals = "differences";
    std::optional<double> normalErrorP95Deg, normalErrorMaxDeg;

    double fpsMedian() const { return gpuMsMedian > 0 ? 1000.0 / gpuMsMedian : 0.0; }
    double fpsP5() const { return gpuMsP95 > 0 ? 1000.0 / gpuMsP95 : 0.0; }   // 5th percentile fps
    double fpsP95() const { return gpuMsP5 > 0 ? 1000.0 / gpuMsP5 : 0.0; }    // 95th percentile fps
    double trianglesPerSecond() const { return double(trianglesPerFrame) * fpsMedian(); }
    std::optional<double> fragmentsPerCoveredPixel() const;
};

struct BenchEnvironment {
    std::string vendor, renderer, version, platform, date, commandLine;
    int width = 0, height = 0, frames = 0, warmupFrames = 0;
    bool statistics = false;
};

// The thesis's frame rate (GeForce GTX 560, 800×600) for a case, when it has one.
std::optional<double> thesisFps(int table, const std::string& name, const std::string& surface,
                                const std::string& variant, int instances);

// Percentile p ∈ [0, 100] of values, linearly interpolated between order statistics; 0 when empty.
double percentile(std::vector<double> values, double p);

// Output formats (pure functions, so tests can check them without a GPU).
std::string csvHeader();
std::string csvRow(const CaseResult& r, const BenchEnvironment& env);
std::string markdownReport(const std::vector<CaseResult>& results, const BenchEnvironment& env);
// Reads a results.csv (csvHeader's columns, in any order; draws_per_frame may be absent, as in
// older runs: one draw); a Schema error naming the line and column when the file does not hold such
// a table or its rows differ in frame size. size receives the rows' width and height.
Result<std::vector<CaseResult>> parseResultsCsv(const std::string& text, std::array<int, 2>& size);
// Results of several runs, one per case: a later run's case replaces an earlier run's.
std::vector<CaseResult> mergeResults(const std::vector<std::vector<CaseResult>>& runs);
// Figures like the thesis's 18 (fps per map and surface), 19 (mean fps per map) and 20 (mean fps per
// procedural effect and instance count); empty when the results hold no case for that figure.
std::string svgFigure18(const std::vector<CaseResult>& results);
std::string svgFigure19(const std::vector<CaseResult>& results);
std::string svgFigure20(const std::vector<CaseResult>& results);

// --merge: the results of several runs' results.csv files in one report (bench_merge.cpp).
int runMerge(const BenchOptions& options, std::ostream& log);
// Runs the benchmark; progress goes to log. Returns 0, or 1 (with a message on log) on failure.
int runBenchmark(const BenchOptions& options, std::ostream& log);

}  // namespace relevo::bench
