// relevo bench --merge: the results of several runs (each its results.csv) in one report.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/bench/bench.h"
#include "core/atomic_file.h"

namespace relevo::bench {

// Merged results keep no one device line: results.md names the source files instead.
int runMerge(const BenchOptions& o, std::ostream& log) {
    std::vector<std::vector<CaseResult>> runs;
    BenchEnvironment env;
    env.renderer = "merged runs";
    env.commandLine = o.commandLine;
    for (const std::string& path : o.merge) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        std::array<int, 2> size{};
        Result<std::vector<CaseResult>> results =
            in ? parseResultsCsv(text.str(), size) : Result<std::vector<CaseResult>>(Diagnostic::error(ErrorCode::FileIo, "cannot read the file"));
        if (results && env.width && std::array<int, 2>{env.width, env.height} != size)
            results = Diagnostic::error(ErrorCode::Schema, "a frame size unlike the other files'");
        if (!results) {
            log << "relevo bench: " << path << ": " << results.error().message << "\n";
            return 1;
        }
        env.width = size[0];
        env.height = size[1];
        runs.push_back(std::move(*results));
        env.vendor += (env.vendor.empty() ? "" : ", ") + path;
    }
    env.version = env.platform = env.date = "see the merged files";
    const std::vector<CaseResult> merged = mergeResults(runs);
    std::string csv = csvHeader();
    for (const CaseResult& r : merged) csv += csvRow(r, env);
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    for (auto [name, contents] : {std::pair{"results.csv", csv}, std::pair{"results.md", markdownReport(merged, env)},
                                  std::pair{"figure18.svg", svgFigure18(merged)}, std::pair{"figure19.svg", svgFigure19(merged)},
                                  std::pair{"figure20.svg", svgFigure20(merged)}}) {
        if (contents.empty()) continue;
        const std::string path = (std::filesystem::path(o.outDir) / name).string();
        if (Status written = writeFileAtomically(path, contents); !written) {
            log << "relevo bench: " << written.error().message << "\n";
            return 1;
        }
        log << "wrote " << path << "\n";
    }
    return 0;
}

}  // namespace relevo::bench
