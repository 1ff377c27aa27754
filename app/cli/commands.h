// The relevo commands: each is a name, a one-line summary, its usage text and a function.
#pragma once
#include <string>
#include <vector>

namespace relevo::cli {

struct Command {
    const char* name;
    const char* summary;
    const char* usage;  // the full --help text after the summary
    int (*run)(const std::vector<std::string>& args);
    bool drawingOptions = false;  // --help also lists the shared drawing options (render_options.h)
};

const std::vector<Command>& commands();

int runValidate(const std::vector<std::string>& args);
int runEval(const std::vector<std::string>& args);
int runBounds(const std::vector<std::string>& args);
int runFormat(const std::vector<std::string>& args);
int runNodes(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);
int runBake(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);  // app/bench/bench_cli.cpp
int runMain(const std::vector<std::string>& args);  // relevo with no command

// The editor (relevo edit PRESET); editorAvailable() is false in builds without it.
bool editorAvailable();
int runEdit(const std::vector<std::string>& args);

}  // namespace relevo::cli
