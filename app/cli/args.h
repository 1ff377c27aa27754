// Command-line argument parsing shared by every relevo command: positionals, --flag value, --switch.
#pragma once
#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace relevo::cli {

enum ExitCode { kOk = 0, kBadInput = 1, kBadUsage = 2 };

// Thrown for bad usage; main prints the message with the command's usage and exits 2.
struct UsageError {
    std::string message;
};

class Args {
public:
    // valueFlags take a value ("--size 800x600" or "--size=800x600"); switches take none.
    Args(const std::vector<std::string>& argv, const std::set<std::string>& valueFlags,
         const std::set<std::string>& switches);

    const std::vector<std::string>& positionals() const { return positionals_; }
    std::string positional(std::size_t i, const char* what) const;  // throws UsageError when missing
    void expectPositionals(std::size_t count) const;               // throws when more are given
    bool has(const std::string& flag) const;
    std::optional<std::string> value(const std::string& flag) const;

    // Typed accessors; all throw UsageError naming the flag on malformed values.
    std::optional<int> integer(const std::string& flag, int min, int max) const;
    std::optional<double> number(const std::string& flag) const;
    std::optional<std::vector<double>> numbers(const std::string& flag, std::size_t count) const;  // "a,b,c"
    std::optional<std::array<int, 2>> size(const std::string& flag, int min, int max) const;       // "WxH"
    std::string choice(const std::string& flag, const std::vector<std::string>& choices, const std::string& fallback) const;

private:
    std::vector<std::string> positionals_;
    std::map<std::string, std::string> values_;
    std::set<std::string> switches_;
};

// Parses "a,b,c" into exactly count finite numbers; false when malformed.
bool parseNumberList(const std::string& text, std::size_t count, std::vector<double>& out);

}  // namespace relevo::cli
