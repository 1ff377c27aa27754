// Autosave and crash recovery for the editor: the working preset written every interval to
// relevoConfigDir()/recovery/<name>.autosave.json (atomically), deleted on a clean exit or a save.
// A recovery file still there at the next start means the previous process died. No GL or UI.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/preset.h"

namespace relevo {

// Seconds between autosaves: RELEVO_AUTOSAVE_SECONDS when set to a positive number, else 60.
double autosaveIntervalSeconds();

class Autosave {
public:
    // dir empty: relevoConfigDir()/recovery. name: the document's file stem ("untitled" when unsaved).
    explicit Autosave(std::string dir = {});
    const std::string& dir() const { return dir_; }
    // The recovery file of a document (by its file path; empty for an unsaved one).
    std::string recoveryPath(const std::string& documentPath) const;

    // Writes the preset, with the document's path recorded, atomically.
    bool write(const Preset& preset, const std::string& documentPath, std::string& error) const;
    // Removes the document's recovery file (clean exit, save); true when none is left.
    bool discard(const std::string& documentPath) const;

    struct Recovery {
        std::string recoveryFile;
        std::string documentPath;  // the file the work belonged to; empty when it was never saved
        Preset preset;
    };
    // Every readable recovery file left by a previous process, newest first.
    std::vector<Recovery> pending() const;

private:
    std::string dir_;
};

}  // namespace relevo
