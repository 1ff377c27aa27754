// Formatting of diagnostics.
#include "core/diagnostic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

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

std::string formatDiagnostic(const Diagnostic& d) {
    std::string out;
    if (!d.file.empty()) out += escapeControlCharacters(d.file);
    if (d.line > 0) out += ":" + std::to_string(d.line) + (d.column > 0 ? ":" + std::to_string(d.column) : "");
    if (!d.pointer.empty()) out += (out.empty() ? "" : ":") + escapeControlCharacters(d.pointer);
    if (!out.empty()) out += ": ";
    out += d.severity == Severity::Error ? "error: " : "warning: ";
    out += escapeControlCharacters(d.message);
    if (d.nodeId >= 0 && d.message.find("node " + std::to_string(d.nodeId)) == std::string::npos)
        out += " (node " + std::to_string(d.nodeId) + ")";
    return out;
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
