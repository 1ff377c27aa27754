// Runs a shell command for tests that drive the relevo executable as a user would.
#pragma once
#include <string>

namespace relevo::test {

struct CommandResult {
    int exitCode = -1;  // -1 when the command did not exit normally
    std::string out;  // stdout and stderr together
};

// Runs `command` through the shell with stderr merged into stdout.
CommandResult runShell(const std::string& command);

}  // namespace relevo::test
