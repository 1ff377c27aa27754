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
// The same, run in folder dir (relative paths and the messages that name them stay short).
CommandResult runShellIn(const std::string& dir, const std::string& command);

// s as one single-quoted shell word, whatever it holds.
std::string shellQuote(const std::string& s);

}  // namespace relevo::test
