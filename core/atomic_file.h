// Crash-safe file writing: the target is always either the complete old or the complete new file.
#pragma once
#include <functional>
#include <string>
#include <string_view>

#include "core/result.h"

namespace relevo {

struct AtomicWriteHooks {
    // Called after the temporary file is complete and flushed, just before it is renamed over the
    // target. Tests use it to simulate a crash at the worst moment (by throwing or killing the process).
    std::function<void()> beforeRename;
};

struct AtomicWriteOptions {
    // By default a target that is a symbolic link, a FIFO or a read-only file is refused: replacing it
    // with a regular file is rarely what was meant. force replaces it (a link itself, never its target).
    // Folders and devices are refused even with force.
    bool force = false;
};

// Writes contents to a temporary file in the target's folder (created with mkstemp: an unpredictable
// name, opened O_EXCL, so nothing planted there can redirect the write), flushes it to disk, then
// renames it over path (an atomic replace on POSIX file systems). On any failure (a short write,
// ENOSPC, EFBIG, a refused target) the temporary file is removed, the target is untouched and the
// error (FileIo, WriteRefused) names the file and the cause.
Status writeFileAtomically(const std::string& path, std::string_view contents, const AtomicWriteHooks& hooks = {},
                           const AtomicWriteOptions& options = {});

// Why path may not be replaced by a regular file under options (WriteRefused, or FileIo when it cannot
// be examined); ok when it may, or does not exist. writeFileAtomically checks this itself; writers
// that must know before doing expensive work call it.
Status replaceRefusal(const std::string& path, const AtomicWriteOptions& options = {});

// Reads a whole file, refusing files larger than maxBytes (FileTooLarge) and anything but a regular
// file (NotRegularFile: folders, FIFOs, devices, never opened blocking, never read). The error's file
// is path; a file that does not exist is FileMissing.
Result<std::string> readFile(const std::string& path, std::size_t maxBytes);

// Reads a whole file the editor keeps for itself (recovery files, the recent-files list), which a
// planted file must not be able to stand in for: only a regular file owned by this user (st_uid ==
// geteuid()), never through a symbolic link (O_NOFOLLOW), at most maxBytes. It is opened O_NONBLOCK
// and checked with fstat before any read, so a FIFO or device never blocks. The error's file is path,
// its message the reason; a missing file is FileMissing (callers ignore it without a log line).
Result<std::string> readOwnRegularFile(const std::string& path, std::size_t maxBytes);

}  // namespace relevo
