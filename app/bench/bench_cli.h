// `bench` command-line parsing, shared by relevo and relevo-render.
#pragma once
#include <string>
#include <vector>

namespace relevo::cli {

extern const char* const kBenchSummary;
extern const char* const kBenchUsage;

// Parses the flags and runs the benchmark. Throws UsageError on bad usage; returns 0 or 1.
// program names the executable in the recorded command line ("relevo" or "relevo-render").
int runBenchCommand(const std::vector<std::string>& args, const std::string& program);

// relevo bench (the commands table entry).
int runBench(const std::vector<std::string>& args);

}  // namespace relevo::cli
