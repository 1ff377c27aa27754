// Formatting of diagnostics.
#include "core/diagnostic.h"

#include <algorithm>

namespace relevo {

std::string formatDiagnostic(const Diagnostic& d) {
    std::string out;
    if (!d.file.empty()) out += d.file;
    if (d.line > 0) out += ":" + std::to_string(d.line) + (d.column > 0 ? ":" + std::to_string(d.column) : "");
    if (!d.pointer.empty()) out += (out.empty() ? "" : ":") + d.pointer;
    if (!out.empty()) out += ": ";
    out += d.severity == Severity::Error ? "error: " : "warning: ";
    out += d.message;
    if (d.nodeId >= 0 && d.message.find("node " + std::to_string(d.nodeId)) == std::string::npos)
        out += " (node " + std::to_string(d.nodeId) + ")";
    return out;
}

bool hasErrors(const Diagnostics& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace relevo
