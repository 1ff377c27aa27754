// Shell commands for tests.
#include "tests/support/process.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace relevo::test {

CommandResult runShell(const std::string& command) {
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return {};
    CommandResult result;
    std::array<char, 4096> buffer{};
    while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) result.out.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

CommandResult runShellIn(const std::string& dir, const std::string& command) {
    return runShell("cd " + shellQuote(dir) + " && " + command);
}

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

}  // namespace relevo::test
