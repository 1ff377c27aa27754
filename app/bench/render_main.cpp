// relevo-render: the render-only executable (no OpenImageIO, GLFW or ImGui) that travels to a GPU
// machine with nothing but libepoxy and the driver. One command: bench.
#include <exception>
#include <iostream>

#include "app/bench/bench_cli.h"
#include "app/cli/args.h"

using namespace relevo::cli;

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    const std::string help = "usage: relevo-render bench [flags]   (relevo-render bench --help lists them)\n";
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::cout << "relevo-render — render-only build of relevo\n" << help;
        return args.empty() ? kBadUsage : kOk;
    }
    if (args[0] != "bench") {
        std::cerr << "relevo-render: unknown command '" << args[0] << "'\n" << help;
        return kBadUsage;
    }
    args.erase(args.begin());
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            std::cout << "relevo-render bench: " << kBenchSummary << "\n" << kBenchUsage;
            return kOk;
        }
    try {
        return runBenchCommand(args, "relevo-render");
    } catch (const UsageError& e) {
        std::cerr << "relevo-render bench: " << e.message << "\n" << kBenchUsage;
        return kBadUsage;
    } catch (const std::exception& e) {
        std::cerr << "relevo-render: internal error: " << e.what() << "\n";
        return kBadInput;
    }
}
