// relevo's entry point: dispatches to a command, prints help, maps usage errors to exit code 2.
#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/render_options.h"

using namespace relevo::cli;

namespace {

void printHelp() {
    std::cout << "relevo — material authoring with tessellated displacement beside parallax occlusion mapping\n\n"
                 "usage: relevo [COMMAND] [ARGS]\n"
                 "With no command, relevo runs its main job on the default material.\n\ncommands:\n";
    for (const Command& c : commands()) std::cout << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary << "\n";
    std::cout << "\nrelevo COMMAND --help shows a command's options. Exit codes: 0 ok, 1 bad input, 2 bad usage.\n";
}

}  // namespace

int main(int argc, char** argv) {
    // Past a file size limit (ulimit -f) write() must fail with EFBIG, reported like a full disk,
    // instead of SIGXFSZ killing relevo with a temporary file left behind.
    std::signal(SIGXFSZ, SIG_IGN);
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
        printHelp();
        return kOk;
    }
    const Command* command = nullptr;
    if (!args.empty() && args[0][0] != '-') {
        for (const Command& c : commands())
            if (args[0] == c.name) command = &c;
        if (!command) {
            std::cerr << "relevo: unknown command '" << args[0] << "' (relevo --help lists them)\n";
            return kBadUsage;
        }
        args.erase(args.begin());
    }
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            if (command)
                std::cout << "relevo " << command->name << ": " << command->summary << "\n"
                          << command->usage << (command->drawingOptions ? std::string("\n") + kRenderOptionsHelp : "");
            else printHelp();
            return kOk;
        }
    try {
        return command ? command->run(args) : runMain(args);
    } catch (const UsageError& e) {
        std::cerr << "relevo" << (command ? std::string(" ") + command->name : "") << ": " << e.message << "\n";
        if (command) std::cerr << command->usage;
        return kBadUsage;
    } catch (const std::exception& e) {
        std::cerr << "relevo: internal error: " << e.what() << "\n";
        return kBadInput;
    }
}
