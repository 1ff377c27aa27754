// `bench [--table 1|2|adaptive|normals|all] [--frames N] [--warmup N] [--case-seconds S] [--size WxH] [--out DIR] [--presets DIR] [--quick] [--match WORDS] [--instances-per-draw N] [--merge FILES] [--noise-lookup NAME]`.
#include "app/bench/bench_cli.h"

#include <iostream>
#include <sstream>

#include "app/bench/bench.h"
#include "app/bench/responsiveness.h"
#include "app/cli/args.h"

#ifndef RELEVO_MATERIALS_DIR
#define RELEVO_MATERIALS_DIR "materials"
#endif

namespace relevo::cli {

const char* const kBenchSummary = "reproduce the thesis's Tables 1 and 2 (GPU timings, CSV, Markdown, SVG charts)";
const char* const kBenchUsage =
    "usage: bench [--table 1|2|adaptive|normals|all|editor] [--frames N] [--warmup N] [--case-seconds S] [--size WxH] [--out DIR] [--presets DIR] [--quick] [--match WORDS] [--instances-per-draw N] [--merge FILES] [--noise-lookup NAME] [--path specialised|interpreted]\n"
    "Headless through EGL, no vsync. Per case: warm-up frames, then N timed frames (default 300), each\n"
    "timed with GL_TIME_ELAPSED through a ring of queries; median, p5 and p95 ms and their fps, wall fps,\n"
    "triangles per frame and per second, fragment-shader invocations per covered pixel.\n"
    "  --table 1    baked maps (materials/bench/*.json, baked at 128²..1024²) × sphere, cylinder, torus:\n"
    "               tessellation level 64 (image_height + normal map) vs POM level 16, soft shadows off\n"
    "  --table 2    lumpy, marble, ridge × surfaces × 1, 10, 100, 1000, 10000 instances (one instanced draw,\n"
    "               k×k grid, k = ceil(sqrt N), 3 units apart)\n"
    "  --table adaptive  lumpy, marble, ridge on the sphere × 1, 100, 10000 instances × mode: uniform (the\n"
    "               thesis: one patch, level 64) and adaptive (patch grid, 6 pixels per edge, culling); each\n"
    "               case also gets psnr_db against a reference render of the same view at the densest\n"
    "               tessellation (adaptive, 1 pixel per edge, no detail cap) and, for one instance,\n"
    "               normal_error_median_deg of its shaded normals against the CPU's ray-cast true surface\n"
    "  --table normals  lumpy, marble, ridge × sphere, cylinder, torus, one instance, level 64: the thesis's\n"
    "               finite-difference normals against analytic ones — frame time and the normals' error\n"
    "               (median, p95, max °) against the CPU's exact normal where each pixel shaded\n"
    "  --table all  1, 2, adaptive and normals (default)\n"
    "  --table editor  the editor's responsiveness: structural edit → first frame (interpreter) and → the\n"
    "               generated programs drawn, parameter edit → frame, codegen of a 200-node graph, node previews,\n"
    "               the 64-noise-node compile, each path's frame cost (Markdown on stdout, --out's editor.csv;\n"
    "               --size is the viewport, default 320x240)\n"
    "  --warmup N   untimed frames before each case (default 30)\n"
    "  --case-seconds S  stop timing a case after S seconds (at least 10 frames; the CSV's frames\n"
    "               column records how many were timed); default: no limit\n"
    "  --size WxH   framebuffer size (default 800x600, the thesis's)\n"
    "  --out DIR    results.csv, results.md, samples.csv, figure18/19/20.svg (default ./bench-results)\n"
    "  --presets DIR  materials folder (default: the source tree's materials/)\n"
    "  --quick      CI subset: the two 128² maps and instance counts 1 and 10 (adaptive: 1 and 100)\n"
    "  --instances-per-draw N  Table 2: draw a frame's instances N at a time, each draw its own\n"
    "               submission (default: one instanced draw, as the thesis)\n"
    "  --merge A.csv,B.csv  measure nothing: merge results.csv files of earlier runs (a later file's\n"
    "               case replaces an earlier one's) into --out's results.csv, results.md and charts\n"
    "  --match WORDS  only the cases whose progress label has every word, e.g. \"ridge x10000\"\n"
    "  --noise-lookup const_array|texture_1d|texture_2d  where Perlin noise reads its permutation: the old\n"
    "               const array, a 1D integer texture, or the 2D corner table (default; same values in all);\n"
    "               the flag is echoed in results.md, so compare runs with different --out\n"
    "  --path specialised|interpreted  draw with the programs generated for each material (default) or the\n"
    "               graph interpreter (one program for every graph); echoed in results.md like --noise-lookup\n"
    "Progress goes to stderr. Exit 0 ok, 1 failure (no GL context, bad preset), 2 bad usage.\n";

int runBenchCommand(const std::vector<std::string>& argv, const std::string& program) {
    Args args(argv, {"--table", "--frames", "--warmup", "--case-seconds", "--size", "--out", "--presets", "--match", "--instances-per-draw", "--merge", "--noise-lookup", "--path"}, {"--quick"});
    args.expectPositionals(0);
    bench::BenchOptions o;
    const std::string table = args.choice("--table", {"1", "2", "adaptive", "normals", "all", "editor"}, "all");
    if (table == "editor") {
        bench::ResponsivenessOptions r;
        r.presetsDir = args.value("--presets").value_or(RELEVO_MATERIALS_DIR);
        if (const auto size = args.size("--size", 16, 8192)) {
            r.width = (*size)[0];
            r.height = (*size)[1];
        }
        r.outDir = args.value("--out").value_or("bench-results");
        r.quick = args.has("--quick");
        r.commandLine = program + " bench";
        for (const std::string& a : argv) r.commandLine += " " + a;
        return bench::runResponsiveness(r, std::cout, std::cerr);
    }
    o.table1 = table == "1" || table == "all";
    o.table2 = table == "2" || table == "all";
    o.tableAdaptive = table == "adaptive" || table == "all";
    o.tableNormals = table == "normals" || table == "all";
    o.frames = args.integer("--frames", 1, 1000000).value_or(300);
    o.warmupFrames = args.integer("--warmup", 0, 100000).value_or(30);
    o.caseSeconds = args.integer("--case-seconds", 1, 100000).value_or(0);
    const auto size = args.size("--size", 16, 8192).value_or(std::array<int, 2>{800, 600});
    o.width = size[0];
    o.height = size[1];
    o.outDir = args.value("--out").value_or("bench-results");
    o.presetsDir = args.value("--presets").value_or(RELEVO_MATERIALS_DIR);
    o.quick = args.has("--quick");
    o.match = args.value("--match").value_or("");
    o.instancesPerDraw = args.integer("--instances-per-draw", 1, 1000000).value_or(0);
    o.interpreted = args.choice("--path", {"specialised", "interpreted"}, "specialised") == "interpreted";
    o.noiseLookup = *parseNoiseLookup(args.choice("--noise-lookup", {"const_array", "texture_1d", "texture_2d"},
                                                  std::string(noiseLookupName(kDefaultNoiseLookup))));
    if (auto files = args.value("--merge")) {
        std::stringstream list(*files);
        for (std::string f; std::getline(list, f, ',');)
            if (!f.empty()) o.merge.push_back(f);
    }
    o.commandLine = program + " bench";
    for (const std::string& a : argv) o.commandLine += " " + a;
    return bench::runBenchmark(o, std::cerr);
}

int runBench(const std::vector<std::string>& args) { return runBenchCommand(args, "relevo"); }

}  // namespace relevo::cli
