// Autosave and crash recovery for the editor: the working preset written every interval to
// relevoConfigDir()/recovery/ (atomically), deleted on a clean exit or a save. A recovery file still
// there at the next start means the process that wrote it died. No GL or UI.
//
// A recovery file belongs to exactly one document: its name is derived from the document's canonical
// path (stem + hash), and that canonical path is recorded inside. It is offered back only for that
// document, only when the recorded path is the one its name derives from, and only when it is a
// regular file of this user that passes the preset parser's limits (docs/LIMITS.md, "Recovery files").
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/preset.h"

namespace relevo {

// Seconds between autosaves: RELEVO_AUTOSAVE_SECONDS when set to a positive number, else 60.
double autosaveIntervalSeconds();

// The recovery file's first line (a JSON object naming the document) may take at most this many bytes;
// the rest of the file is a preset, under the preset limits.
inline constexpr std::size_t kRecoveryHeaderBytes = 32 * 1024;
// At most this many recovery files of unsaved work are examined at one start (in the folder's order),
// so a folder filled with them cannot stall the start; the rest are left alone, with one log line.
inline constexpr std::size_t kUntitledCandidates = 32;

class Autosave {
public:
    // dir empty: relevoConfigDir()/recovery. Each Autosave is one session: the unsaved work it writes
    // goes to a file named by a random session id, so two editors never share one.
    explicit Autosave(std::string dir = {});
    const std::string& dir() const { return dir_; }

    // The key of a document's recovery: its absolute path with symbolic links, "." and ".." resolved
    // (the parts that exist); "" for an unsaved document.
    static std::string canonicalDocument(const std::string& documentPath);
    // The recovery file of a document (by its file path; empty for this session's unsaved work).
    std::string recoveryPath(const std::string& documentPath) const;

    // Writes the preset, with the document's canonical path recorded, atomically.
    Status write(const Preset& preset, const std::string& documentPath) const;
    // Removes the document's recovery file (clean exit, save); true when none is left.
    bool discard(const std::string& documentPath) const;

    struct Recovery {
        std::string recoveryFile;
        std::string documentPath;  // the canonical path recorded inside; empty for unsaved work
        Preset preset;
    };
    // The recovery left by a process that died, for the document about to be worked on: with a path,
    // that document's own recovery file (at most one); with none, the unsaved work of earlier sessions,
    // newest first. Each candidate refused (not a regular file of this user, a link, a FIFO, too large,
    // not a recovery, another document's path inside, a preset with errors) adds one line naming the
    // file and the reason to ignored; the files of other documents are not candidates, never opened.
    std::vector<Recovery> pending(const std::string& documentPath, std::vector<std::string>* ignored = nullptr) const;

    // Reads and checks one recovery file, which must record expectedDocument (canonical, "" for
    // unsaved work). Else the error, its file the recovery file (FileMissing when there is none; a
    // refused file's atomic_file.h code; Schema for what is not a recovery of this document; the
    // preset's own first error).
    static Result<Recovery> readRecovery(const std::string& file, const std::string& expectedDocument);

private:
    std::vector<Recovery> pendingUntitled(std::vector<std::string>* ignored) const;
    std::string dir_;
    std::string session_;  // 16 hex digits
};

}  // namespace relevo
