// Formatting of diagnostics.
#include "core/diagnostic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>

namespace relevo {
namespace {

// The length of the well-formed UTF-8 sequence at text[i] (overlongs, surrogates and > U+10FFFF are
// not well formed), or 0; cp receives its code point.
std::size_t utf8Sequence(std::string_view text, std::size_t i, std::uint32_t& cp) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    if (c < 0x80) n = 1, cp = c;
    else if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1Fu;
    else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0Fu;
    else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07u;
    else return 0;
    if (i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        const auto cc = static_cast<unsigned char>(text[i + k]);
        if ((cc & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (cc & 0x3Fu);
    }
    const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < smallest[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    return n;
}

// \x1b (digits 2) or \u009b (digits 4), in lower-case hex.
void appendEscape(std::string& out, char kind, std::uint32_t value, int digits) {
    static constexpr char kHex[] = "0123456789abcdef";
    out += '\\';
    out += kind;
    for (int shift = 4 * (digits - 1); shift >= 0; shift -= 4) out += kHex[(value >> shift) & 0xFu];
}

}  // namespace

std::string escapeControlCharacters(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        std::uint32_t cp = 0;
        const std::size_t n = utf8Sequence(text, i, cp);
        if (n == 0) {  // not UTF-8 (a file name may be any bytes)
            appendEscape(out, 'x', static_cast<unsigned char>(text[i]), 2);
            ++i;
            continue;
        }
        if (cp == '\n') out += "\\n";
        else if (cp == '\r') out += "\\r";
        else if (cp == '\t') out += "\\t";
        else if (cp < 0x20 || cp == 0x7F) appendEscape(out, 'x', cp, 2);
        else if (cp >= 0x80 && cp <= 0x9F) appendEscape(out, 'u', cp, 4);
        else out.append(text.substr(i, n));
        i += n;
    }
    return out;
}

namespace {

// "file:line:column:/pointer: " (each part only when set), or "".
std::string locationPrefix(const Diagnostic& d) {
    std::string out;
    if (!d.file.empty()) out += escapeControlCharacters(d.file);
    if (d.line > 0) out += ":" + std::to_string(d.line) + (d.column > 0 ? ":" + std::to_string(d.column) : "");
    if (!d.pointer.empty()) out += (out.empty() ? "" : ":") + escapeControlCharacters(d.pointer);
    if (!out.empty()) out += ": ";
    return out;
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& d) {
    std::string out = locationPrefix(d);
    out += d.severity == Severity::Error ? "error: " : "warning: ";
    out += escapeControlCharacters(d.message);
    // Presentation only: the node is not named twice when the message names it already.
    if (d.nodeId >= 0 && d.message.find("node " + std::to_string(d.nodeId)) == std::string::npos)
        out += " (node " + std::to_string(d.nodeId) + ")";
    return out;
}

std::string formatNodeDiagnostic(const Diagnostic& d, const std::string& nodeLabel) {
    if (d.nodeId < 0 || nodeLabel.empty()) return formatDiagnostic(d);
    std::string rest;
    if (d.pointer.rfind("/nodes/", 0) == 0) {
        const std::size_t end = d.pointer.find('/', 7);  // past the array index
        if (end != std::string::npos) rest = " " + escapeControlCharacters(d.pointer.substr(end + 1));
    }
    return escapeControlCharacters(nodeLabel) + rest + ": " + (d.severity == Severity::Error ? "error: " : "warning: ") +
           escapeControlCharacters(d.message);
}

std::string locatedMessage(const Diagnostic& d) { return locationPrefix(d) + escapeControlCharacters(d.message); }

Diagnostic Diagnostic::error(ErrorCode code, std::string message) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.code = code;
    d.message = std::move(message);
    return d;
}

Diagnostic Diagnostic::warning(ErrorCode code, std::string message) {
    Diagnostic d = error(code, std::move(message));
    d.severity = Severity::Warning;
    return d;
}

Diagnostic Diagnostic::at(std::string jsonPointer, int node) && {
    pointer = std::move(jsonPointer);
    nodeId = node;
    return std::move(*this);
}

Diagnostic Diagnostic::onNode(int node) && {
    nodeId = node;
    return std::move(*this);
}

Diagnostic Diagnostic::inFile(std::string fileName) && {
    file = std::move(fileName);
    return std::move(*this);
}

Diagnostic Diagnostic::atLine(int lineNumber, int columnNumber) && {
    line = lineNumber;
    column = columnNumber;
    return std::move(*this);
}

std::string_view errorCodeName(ErrorCode code) {
    switch (code) {
        case ErrorCode::FileMissing: return "FileMissing";
        case ErrorCode::FileIo: return "FileIo";
        case ErrorCode::FileTooLarge: return "FileTooLarge";
        case ErrorCode::NotRegularFile: return "NotRegularFile";
        case ErrorCode::WriteRefused: return "WriteRefused";
        case ErrorCode::Syntax: return "Syntax";
        case ErrorCode::Schema: return "Schema";
        case ErrorCode::Limit: return "Limit";
        case ErrorCode::UnknownNodeType: return "UnknownNodeType";
        case ErrorCode::UnknownParam: return "UnknownParam";
        case ErrorCode::ParamRange: return "ParamRange";
        case ErrorCode::ParamRule: return "ParamRule";
        case ErrorCode::Link: return "Link";
        case ErrorCode::MissingInput: return "MissingInput";
        case ErrorCode::TypeMismatch: return "TypeMismatch";
        case ErrorCode::Cycle: return "Cycle";
        case ErrorCode::Output: return "Output";
        case ErrorCode::GraphCost: return "GraphCost";
        case ErrorCode::Precision: return "Precision";
        case ErrorCode::Edit: return "Edit";
        case ErrorCode::Image: return "Image";
        case ErrorCode::Mesh: return "Mesh";
        case ErrorCode::Shader: return "Shader";
        case ErrorCode::Gpu: return "Gpu";
        case ErrorCode::NonFinite: return "NonFinite";
        case ErrorCode::Internal: return "Internal";
    }
    return "?";
}

std::ostream& operator<<(std::ostream& out, ErrorCode code) { return out << errorCodeName(code); }

bool isGraphProblem(ErrorCode code) {
    switch (code) {
        case ErrorCode::Schema:
        case ErrorCode::Limit:
        case ErrorCode::UnknownNodeType:
        case ErrorCode::UnknownParam:
        case ErrorCode::ParamRange:
        case ErrorCode::ParamRule:
        case ErrorCode::Link:
        case ErrorCode::MissingInput:
        case ErrorCode::TypeMismatch:
        case ErrorCode::Cycle:
        case ErrorCode::Output:
        case ErrorCode::GraphCost:
        case ErrorCode::Precision: return true;
        case ErrorCode::FileMissing:
        case ErrorCode::FileIo:
        case ErrorCode::FileTooLarge:
        case ErrorCode::NotRegularFile:
        case ErrorCode::WriteRefused:
        case ErrorCode::Syntax:
        case ErrorCode::Edit:
        case ErrorCode::Image:
        case ErrorCode::Mesh:
        case ErrorCode::Shader:
        case ErrorCode::Gpu:
        case ErrorCode::NonFinite:
        case ErrorCode::Internal: return false;
    }
    return false;
}

bool hasErrors(const Diagnostics& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

std::string formatNumber(double x) {
    if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

}  // namespace relevo
