// JSON text checks that come before (or beside) a parse: nesting depth, UTF-8, duplicate keys, a
// complete document followed by more, byte offsets as line and column, and the small formatting of
// values and pointer keys that located messages use. Shared by the preset reader; no schema here.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace relevo {

// "integer", "number", "string", … and a value as a message shows it (type and its first 40 characters).
std::string jsonTypeName(const nlohmann::json& j);
std::string describeJson(const nlohmann::json& j);
// A key as it appears in a JSON pointer (RFC 6901: ~ as ~0, / as ~1).
std::string escapePointerKey(std::string_view key);
// The deepest nesting of arrays and objects, from the text alone (before any parse or copy).
int jsonNestingDepth(std::string_view text);
// The byte offset of the first invalid UTF-8 sequence (overlongs, surrogates, > U+10FFFF too), or npos.
std::size_t firstInvalidUtf8(std::string_view text);
// Every second (third, …) occurrence of a key in one object, with its pointer, in text that parses
// (nlohmann keeps the last silently).
struct DuplicateKey {
    std::string pointer;
    std::string key;
};
std::vector<DuplicateKey> duplicateKeys(std::string_view text);
// text holds a complete JSON document followed by more (what a strict parse calls "expected end of
// input"), told by parsing without the end-of-input check.
bool documentThenMore(std::string_view text);
// 1-based line and column of a byte offset.
void lineColumn(std::string_view text, std::size_t byte, int& line, int& column);

}  // namespace relevo
