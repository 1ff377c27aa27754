// Crash-safe file writing: the target is always either the complete old or the complete new file.
#pragma once
#include <functional>
#include <string>
#include <string_view>

namespace relevo {

struct AtomicWriteHooks {
    // Called after the temporary file is complete and flushed, just before it is renamed over the
    // target. Tests use it to simulate a crash at the worst moment (by throwing or killing the process).
    std::function<void()> beforeRename;
};

// Writes contents to a temporary file in the target's folder, flushes it to disk, then renames it over
// path (an atomic replace on POSIX file systems). On any failure the temporary file is removed, the
// target is untouched, false is returned and error names the file and the cause.
bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error,
                         const AtomicWriteHooks& hooks = {});

// Reads a whole file, refusing files larger than maxBytes. Returns false with error naming the file.
bool readFile(const std::string& path, std::string& contents, std::string& error, std::size_t maxBytes);

}  // namespace relevo
