// The editor's responsiveness, measured headless (relevo bench --table editor, relevo-render bench
// --table editor): structural edit → generate + compile + link + first frame, parameter edit → uniform
// update + frame, and code generation for a generated 200-node graph. What the editor does per edit,
// without the window: the same MaterialRenderer calls PreviewPanel makes.
#pragma once
#include <ostream>
#include <string>

namespace relevo::bench {

struct ResponsivenessOptions {
    std::string presetsDir;  // materials/ (marble.json is the edited material)
    int width = 320, height = 240;  // one preview viewport
    int edits = 12;                 // distinct structural edits (and parameter edits), median reported
    std::string outDir = "bench-results";  // editor.csv goes here
    bool quick = false;  // smoke test: 2 edits, a 64² bake, 2 frames per material (not for publishing)
    std::string commandLine;
};

// Prints a Markdown table (device, driver, date, command, then the rows) to out, writes the rows to
// OUT/editor.csv (measure, median_ms, min_ms, max_ms); progress to log.
int runResponsiveness(const ResponsivenessOptions& options, std::ostream& out, std::ostream& log);

}  // namespace relevo::bench
