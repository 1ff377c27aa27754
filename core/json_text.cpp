// JSON text checks beside a parse.
#include "core/json_text.h"

#include <algorithm>
#include <cstdint>
#include <set>

namespace relevo {
namespace {

using nlohmann::json;

// Duplicate object keys (nlohmann's DOM keeps the last silently): the JSON pointer of every second
// (third, ...) occurrence, found by a SAX pass over text that json::parse accepted. A stack of the
// open containers gives the pointer; an array's frame counts the elements read so far. (nlohmann's
// parser callback would do it in the DOM pass, but its DOM builder then rescans the enclosing
// container after every object, quadratic in a long array of objects.)
class DuplicateKeys final : public nlohmann::json_sax<json> {
public:
    std::vector<DuplicateKey>& found() { return found_; }

    bool null() override { return element(); }
    bool boolean(bool) override { return element(); }
    bool number_integer(number_integer_t) override { return element(); }
    bool number_unsigned(number_unsigned_t) override { return element(); }
    bool number_float(number_float_t, const string_t&) override { return element(); }
    bool string(string_t&) override { return element(); }
    bool binary(binary_t&) override { return element(); }
    bool start_object(std::size_t) override { return open(false); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& name) override {
        if (frames_.empty() || frames_.back().array) return false;
        Frame& f = frames_.back();
        f.key = name;
        if (!f.keys.insert(name).second) {
            std::string pointer;
            for (const Frame& frame : frames_) pointer += "/" + (frame.array ? std::to_string(frame.index) : escapePointerKey(frame.key));
            found_.push_back({std::move(pointer), name});
        }
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::json::exception&) override { return false; }

private:
    struct Frame {
        bool array = false;
        std::size_t index = 0;  // array: elements read so far
        std::string key;        // object: the key being read
        std::set<std::string> keys;
    };
    bool element() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        return true;
    }
    bool open(bool array) {
        frames_.push_back({array, 0, {}, {}});
        return true;
    }
    bool close() {
        if (!frames_.empty()) frames_.pop_back();
        return element();
    }
    std::vector<Frame> frames_;
    std::vector<DuplicateKey> found_;
};

}  // namespace

std::string jsonTypeName(const json& j) {
    if (j.is_number_integer() || j.is_number_unsigned()) return "integer";
    if (j.is_number_float()) return "number";
    return j.type_name();
}

std::string describeJson(const json& j) {
    std::string text = j.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return jsonTypeName(j) + " " + text;
}

std::string escapePointerKey(std::string_view key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
}

int jsonNestingDepth(std::string_view text) {
    int depth = 0, deepest = 0;
    bool inString = false, escaped = false;
    for (char c : text) {
        if (inString) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') inString = true;
        else if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
        else if (c == ']' || c == '}') --depth;
    }
    return deepest;
}

std::size_t firstInvalidUtf8(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        std::size_t n = 0;
        std::uint32_t cp = 0;
        if (c < 0x80) n = 1, cp = c;
        else if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F;
        else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F;
        else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07;
        else return i;
        if (i + n > text.size()) return i;
        for (std::size_t k = 1; k < n; ++k) {
            const auto cc = static_cast<unsigned char>(text[i + k]);
            if ((cc & 0xC0) != 0x80) return i;
            cp = (cp << 6) | (cc & 0x3F);
        }
        const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (cp < smallest[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
        i += n;
    }
    return std::string_view::npos;
}

void lineColumn(std::string_view text, std::size_t byte, int& line, int& column) {
    line = 1;
    column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
}

std::vector<DuplicateKey> duplicateKeys(std::string_view text) {
    DuplicateKeys sax;
    json::sax_parse(text.begin(), text.end(), &sax);
    return std::move(sax.found());
}

bool documentThenMore(std::string_view text) {
    DuplicateKeys sax;  // any SAX consumer: only whether the first document parses matters
    return json::sax_parse(text.begin(), text.end(), &sax, json::input_format_t::json, false);
}

}  // namespace relevo
