// Diagnostics: errors and warnings with a location (file, JSON pointer, node id, line) — errors are
// values at every boundary, never exceptions that escape or aborts.
#pragma once
#include <string>
#include <string_view>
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

// "file:/pointer: error: message (node 3)" — the one format every command prints. The file name,
// pointer and message are passed through escapeControlCharacters, so text that came from a file (an
// unknown key, a node type, a file name) cannot add lines or terminal escape sequences to the output.
std::string formatDiagnostic(const Diagnostic& d);

// Text made safe to print on one line of a terminal: C0 controls and DEL become \n, \r, \t or \xNN
// (ESC is \x1b), C1 controls (U+0080–U+009F, e.g. the 8-bit CSI U+009B) become \uNNNN, and bytes that
// are not UTF-8 become \xNN. Everything else, other UTF-8 included, is kept; a backslash is kept as it
// is, so the result is for reading, not for parsing back.
std::string escapeControlCharacters(std::string_view text);

bool hasErrors(const Diagnostics& diagnostics);

// A number as messages write it: integers plainly (1000000), others with %g (0.04, 1e+07).
std::string formatNumber(double x);

}  // namespace relevo
