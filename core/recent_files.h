// The editor's recent-files list and its config folder: $XDG_CONFIG_HOME/relevo (or ~/.config/relevo).
// Plain file I/O, no GL or UI, so it is testable without a display.
#pragma once
#include <string>
#include <vector>

namespace relevo {

// $XDG_CONFIG_HOME/relevo, else $HOME/.config/relevo; empty when neither variable is set.
std::string relevoConfigDir();

class RecentFiles {
public:
    static constexpr std::size_t kMaxEntries = 10;
    // Empty path: the default, relevoConfigDir()/recent.json.
    explicit RecentFiles(std::string path = {});
    const std::string& path() const { return path_; }
    const std::vector<std::string>& entries() const { return entries_; }

    // Reads the file (a JSON array of absolute paths); a missing or corrupt file gives an empty list.
    void load();
    // Moves path (made absolute) to the front, trims to kMaxEntries and writes the file atomically.
    bool add(const std::string& path, std::string& error);
    bool remove(const std::string& path, std::string& error);
    bool save(std::string& error) const;

private:
    std::string path_;
    std::vector<std::string> entries_;
};

}  // namespace relevo
