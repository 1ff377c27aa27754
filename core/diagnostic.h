// Diagnostics: errors and warnings with a location (file, JSON pointer, node id, line) — errors are
// values at every boundary, never exceptions that escape or aborts.
#pragma once
#include <string>
#include <vector>

namespace relevo {

enum class Severity { Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string message;
    std::string file;     // empty when not from a file
    std::string pointer;  // JSON pointer into the preset, e.g. /nodes/3/params/octaves
    int nodeId = -1;      // the node it concerns, or -1
    int line = 0;         // 1-based line in file or generated source, or 0
    int column = 0;
};

using Diagnostics = std::vector<Diagnostic>;

// "file:/pointer: error: message (node 3)" — the one format every command prints.
std::string formatDiagnostic(const Diagnostic& d);
bool hasErrors(const Diagnostics& diagnostics);

}  // namespace relevo
