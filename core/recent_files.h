// The editor's recent-files list and its config folder: $XDG_CONFIG_HOME/relevo (or ~/.config/relevo).
// Plain file I/O, no GL or UI, so it is testable without a display.
#pragma once
#include <string>
#include <vector>

#include "core/result.h"

namespace relevo {

// $XDG_CONFIG_HOME/relevo, else $HOME/.config/relevo; empty when neither variable is set.
std::string relevoConfigDir();

class RecentFiles {
public:
    static constexpr std::size_t kMaxEntries = 10;
    static constexpr std::size_t kMaxFileBytes = 1 << 20;
    static constexpr std::size_t kMaxPathBytes = 4096;  // PATH_MAX
    // Empty path: the default, relevoConfigDir()/recent.json.
    explicit RecentFiles(std::string path = {});
    const std::string& path() const { return path_; }
    const std::vector<std::string>& entries() const { return entries_; }

    // Reads the file (a JSON array of absolute paths); a missing or refused file gives an empty list.
    // It is read as atomic_file.h's readOwnRegularFile reads (a FIFO, device, link, other user's or
    // oversized file is never read: no hang); entries that are not absolute paths of a sane length
    // without control characters are dropped. Returns why the file or some entries were ignored (one
    // line naming the file), "" when nothing was.
    std::string load();
    // Moves path (made absolute) to the front, trims to kMaxEntries and writes the file atomically.
    Status add(const std::string& path);
    Status remove(const std::string& path);
    Status save() const;

private:
    std::string path_;
    std::vector<std::string> entries_;
};

}  // namespace relevo
