// Preset loading (schema checks with JSON pointers) and canonical, atomic saving.
#include "core/preset.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/limits.h"
#include "core/node_def.h"
#include "core/settings_table.h"
#include "core/validate.h"

namespace relevo {
namespace {

using nlohmann::json;
using ordered = nlohmann::ordered_json;

// [SECTION] Reading helpers
std::string jsonTypeName(const json& j) {
    if (j.is_number_integer() || j.is_number_unsigned()) return "integer";
    if (j.is_number_float()) return "number";
    return j.type_name();
}

std::string describe(const json& j) {
    std::string text = j.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return jsonTypeName(j) + " " + text;
}

// JSON pointer escaping (RFC 6901) for keys that appear in pointers.
std::string escapeKey(std::string_view key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
}

// Deepest nesting of arrays/objects, found by scanning the text before any parse or copy happens.
int nestingDepth(std::string_view text) {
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

// The byte offset of the first invalid UTF-8 sequence, or npos (overlongs, surrogates, > U+10FFFF refused).
std::size_t invalidUtf8(std::string_view text) {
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

// Duplicate object keys (nlohmann's DOM keeps the last silently): the JSON pointer of every second
// (third, ...) occurrence, found by a SAX pass over text that json::parse accepted. A stack of the
// open containers gives the pointer; an array's frame counts the elements read so far. (nlohmann's
// parser callback would do it in the DOM pass, but its DOM builder then rescans the enclosing
// container after every object, quadratic in a long array of objects.)
class DuplicateKeys final : public nlohmann::json_sax<json> {
public:
    struct Found {
        std::string pointer;
        std::string key;
    };
    const std::vector<Found>& found() const { return found_; }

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
            for (const Frame& frame : frames_) pointer += "/" + (frame.array ? std::to_string(frame.index) : escapeKey(frame.key));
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
    std::vector<Found> found_;
};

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

class Reader {
public:
    Reader(std::string file, Diagnostics& d) : file_(std::move(file)), diagnostics_(d) {}

    void error(ErrorCode code, const std::string& pointer, std::string message, int node = -1) {
        diagnostics_.push_back(Diagnostic::error(code, std::move(message)).inFile(file_).at(pointer, node));
    }
    void warning(ErrorCode code, const std::string& pointer, std::string message, int node = -1) {
        diagnostics_.push_back(Diagnostic::warning(code, std::move(message)).inFile(file_).at(pointer, node));
    }
    void add(Diagnostic d) { diagnostics_.push_back(std::move(d).inFile(file_)); }

    // Reports every key of an object that is not in the allowed list.
    void unknownKeys(const json& object, const std::string& pointer, std::initializer_list<std::string_view> allowed,
                     bool asWarning = false) {
        for (const auto& [key, value] : object.items()) {
            bool known = false;
            for (std::string_view a : allowed) known = known || key == a;
            if (known) continue;
            const std::string message = "unknown key '" + key + "'";
            if (asWarning) warning(ErrorCode::Schema, pointer + "/" + escapeKey(key), message + " (ignored; it will not be saved)");
            else error(ErrorCode::Schema, pointer + "/" + escapeKey(key), message);
        }
    }

    bool string(const json& j, const std::string& pointer, std::string& out, std::size_t maxBytes = limits::kStringBytes) {
        if (!j.is_string()) return fail(ErrorCode::Schema, pointer, "expected string, got " + describe(j));
        const auto& s = j.get_ref<const std::string&>();
        if (s.size() > maxBytes) return fail(ErrorCode::Limit, pointer, "string longer than " + std::to_string(maxBytes) + " bytes");
        out = s;
        return true;
    }

    // outside: the code of a value of the right type outside [min, max] (ParamRange, or Schema for ids).
    bool integer(const json& j, const std::string& pointer, int min, int max, int& out, ErrorCode outside = ErrorCode::ParamRange) {
        const std::string range = "integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
        if (!(j.is_number_integer() || j.is_number_unsigned()))
            return fail(ErrorCode::Schema, pointer, "expected " + range + ", got " + describe(j));
        const bool inRange = j.is_number_unsigned()
                                 ? j.get<std::uint64_t>() <= static_cast<std::uint64_t>(max) &&
                                       static_cast<std::int64_t>(j.get<std::uint64_t>()) >= min
                                 : j.get<std::int64_t>() >= min && j.get<std::int64_t>() <= max;
        if (!inRange) return fail(outside, pointer, "expected " + range + ", got " + j.dump());
        out = j.get<int>();
        return true;
    }

    bool number(const json& j, const std::string& pointer, double min, double max, double& out) {
        if (!j.is_number()) return fail(ErrorCode::Schema, pointer, "expected number, got " + describe(j));
        const double x = j.get<double>();
        if (!std::isfinite(x)) return fail(ErrorCode::ParamRange, pointer, "expected a finite number, got " + j.dump());
        if (x < min || x > max)
            return fail(ErrorCode::ParamRange, pointer,
                        "expected number in [" + json(min).dump() + ", " + json(max).dump() + "], got " + j.dump());
        out = x;
        return true;
    }

    bool numbers(const json& j, const std::string& pointer, int count, double min, double max, double* out) {
        if (!j.is_array() || j.size() != static_cast<std::size_t>(count))
            return fail(ErrorCode::Schema, pointer, "expected an array of " + std::to_string(count) + " numbers, got " + describe(j));
        bool ok = true;
        for (int i = 0; i < count; ++i)
            ok = number(j[static_cast<std::size_t>(i)], pointer + "/" + std::to_string(i), min, max, out[i]) && ok;
        return ok;
    }

    bool boolean(const json& j, const std::string& pointer, bool& out) {
        if (!j.is_boolean()) return fail(ErrorCode::Schema, pointer, "expected true or false, got " + describe(j));
        out = j.get<bool>();
        return true;
    }

    const std::string& file() const { return file_; }

private:
    bool fail(ErrorCode code, const std::string& pointer, std::string message) {
        error(code, pointer, std::move(message));
        return false;
    }
    std::string file_;
    Diagnostics& diagnostics_;
};

// [SECTION] Material
bool readParam(Reader& r, const ParamDef& def, const json& j, const std::string& pointer, ParamValue& out) {
    out.type = def.type;
    switch (def.type) {
        case ParamType::Float: return r.number(j, pointer, def.min, def.max, out.number[0]);
        case ParamType::Int: {
            int v = 0;
            if (!r.integer(j, pointer, static_cast<int>(def.min), static_cast<int>(def.max), v)) return false;
            out.number[0] = v;
            return true;
        }
        case ParamType::Enum: {
            std::string name;
            if (!j.is_string()) {
                std::string choices;
                for (const auto& n : def.enumNames) choices += (choices.empty() ? "" : ", ") + ("\"" + n + "\"");
                r.error(ErrorCode::Schema, pointer, "expected one of " + choices + ", got " + describe(j));
                return false;
            }
            name = j.get<std::string>();
            for (std::size_t i = 0; i < def.enumNames.size(); ++i)
                if (def.enumNames[i] == name) {
                    out.number[0] = double(i);
                    return true;
                }
            std::string choices;
            for (const auto& n : def.enumNames) choices += (choices.empty() ? "" : ", ") + ("\"" + n + "\"");
            r.error(ErrorCode::ParamRange, pointer, "expected one of " + choices + ", got \"" + name + "\"");
            return false;
        }
        case ParamType::Vec2:
        case ParamType::Vec3:
        case ParamType::Color:
            if (def.inputValue && def.type == ParamType::Vec3 && j.is_number()) {  // a generic input's value: one number
                if (!r.number(j, pointer, def.min, def.max, out.number[0])) return false;
                out.number[1] = out.number[2] = out.number[0];
                return true;
            }
            return r.numbers(j, pointer, componentCount(def.type), def.min, def.max, out.number.data());
        case ParamType::String: {
            if (!r.string(j, pointer, out.text, static_cast<std::size_t>(def.max))) return false;
            if (Status valid = checkParamValue(def, out); !valid) {
                r.add(std::move(valid).error().at(pointer));
                return false;
            }
            return true;
        }
    }
    return false;
}

bool readNode(Reader& r, const json& j, const std::string& pointer, Node& node) {
    if (!j.is_object()) {
        r.error(ErrorCode::Schema, pointer, "expected a node object, got " + describe(j));
        return false;
    }
    r.unknownKeys(j, pointer, {"id", "type", "params"});
    bool ok = true;
    if (!j.contains("id")) ok = (r.error(ErrorCode::Schema, pointer, "node has no 'id'"), false);
    else ok = r.integer(j["id"], pointer + "/id", 1, limits::kMaxNodeId, node.id, ErrorCode::Schema) && ok;
    if (!j.contains("type")) return (r.error(ErrorCode::Schema, pointer, "node has no 'type'", node.id), false);
    if (!r.string(j["type"], pointer + "/type", node.type, 64)) return false;
    const NodeDef* def = findNodeDef(node.type);
    if (!def) {
        r.error(ErrorCode::UnknownNodeType, pointer + "/type", "unknown node type '" + node.type + "'", node.id);
        return false;
    }
    for (const ParamDef& p : def->params) node.params[p.name] = p.defaultValue;
    if (!j.contains("params")) return ok;
    const json& params = j["params"];
    if (!params.is_object()) {
        r.error(ErrorCode::Schema, pointer + "/params", "expected an object of parameters, got " + describe(params), node.id);
        return false;
    }
    for (const auto& [name, value] : params.items()) {
        const std::string at = pointer + "/params/" + escapeKey(name);
        const int index = def->paramIndex(name);
        if (index < 0) {
            r.error(ErrorCode::UnknownParam, at, "node type '" + node.type + "' has no parameter '" + name + "'", node.id);
            ok = false;
            continue;
        }
        ok = readParam(r, def->params[static_cast<std::size_t>(index)], value, at, node.params[name]) && ok;
    }
    return ok;
}

bool readPinRef(Reader& r, const json& j, const std::string& pointer, PinRef& out) {
    if (!j.is_object()) {
        r.error(ErrorCode::Schema, pointer, "expected {\"node\": id, \"pin\": name}, got " + describe(j));
        return false;
    }
    r.unknownKeys(j, pointer, {"node", "pin"});
    bool ok = true;
    if (!j.contains("node")) ok = (r.error(ErrorCode::Schema, pointer, "missing 'node'"), false);
    else ok = r.integer(j["node"], pointer + "/node", 1, limits::kMaxNodeId, out.node, ErrorCode::Schema) && ok;
    if (!j.contains("pin")) ok = (r.error(ErrorCode::Schema, pointer, "missing 'pin'"), false);
    else ok = r.string(j["pin"], pointer + "/pin", out.pin, 64) && ok;
    return ok;
}

bool readSetting(Reader& r, const SettingDef& d, const json& j, const std::string& pointer, MaterialSettings& s) {
    SettingValue v = d.get(s);
    switch (d.type) {
        case SettingType::Number:
            if (!r.number(j, pointer, d.min, d.max, v[0])) return false;
            break;
        case SettingType::Integer: {
            int x = 0;
            if (!r.integer(j, pointer, static_cast<int>(d.min), static_cast<int>(d.max), x)) return false;
            v[0] = x;
            break;
        }
        case SettingType::Bool: {
            bool b = false;
            if (!r.boolean(j, pointer, b)) return false;
            v[0] = b ? 1 : 0;
            break;
        }
        case SettingType::Choice: {
            std::string name;
            if (!r.string(j, pointer, name, 32)) return false;
            const SettingChoice* c = d.choice(name);
            if (!c) {
                r.error(ErrorCode::ParamRange, pointer, d.expectedChoices() + ", got \"" + name + "\"");
                return false;
            }
            v[0] = c->value;
            break;
        }
        case SettingType::Patches:
            if (!r.numbers(j, pointer, d.components, d.min, d.max, v.data())) return false;
            for (int c = 0; c < d.components; ++c)
                if (v[static_cast<std::size_t>(c)] != std::floor(v[static_cast<std::size_t>(c)])) {
                    r.error(ErrorCode::ParamRange, pointer, "expected two whole numbers [U, V]");
                    return false;
                }
            break;
        case SettingType::Direction:
            if (!r.numbers(j, pointer, d.components, d.min, d.max, v.data())) return false;
            break;
    }
    d.set(s, v);
    return true;
}

// Every key of core/settings_table.h, then the rules between settings once each one read.
bool readSettings(Reader& r, const json& j, MaterialSettings& s) {
    const std::string at = "/settings";
    if (!j.is_object()) {
        r.error(ErrorCode::Schema, at, "expected an object, got " + describe(j));
        return false;
    }
    for (const auto& [key, value] : j.items())
        if (const SettingDef* d = findSetting(key); !d || d->key != key)
            r.error(ErrorCode::UnknownParam, at + "/" + escapeKey(key), "unknown key '" + key + "'");
    bool ok = true;
    for (const SettingDef& d : settingDefs())
        if (const std::string key(d.key); j.contains(key)) ok = readSetting(r, d, j[key], at + "/" + key, s) && ok;
    if (!ok) return false;
    for (const SettingProblem& p : settingsConflicts(s)) {
        r.error(ErrorCode::ParamRule, at + "/" + p.key, p.message);
        ok = false;
    }
    return ok;
}

// [SECTION] Editor state: cosmetic, so problems are warnings and the offending entry is dropped.
void readEditor(Reader& r, const json& j, const Graph& graph, EditorState& e) {
    const std::string at = "/editor";
    if (!j.is_object()) {
        r.warning(ErrorCode::Schema, at, "expected an object, got " + describe(j) + "; editor state ignored");
        return;
    }
    r.unknownKeys(j, at, {"nodes", "view"}, true);
    if (j.contains("nodes")) {
        const json& nodes = j["nodes"];
        if (!nodes.is_object()) r.warning(ErrorCode::Schema, at + "/nodes", "expected an object of node positions; ignored");
        else
            for (const auto& [key, value] : nodes.items()) {
                const std::string p = at + "/nodes/" + escapeKey(key);
                // Decimal digits only, at most kMaxNodeId: strtol alone would take " +7" and wrap
                // "4294967297" onto node 1.
                const bool digits = !key.empty() && key.size() <= 7 &&
                                    std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; });
                const long id = digits ? std::strtol(key.c_str(), nullptr, 10) : -1;
                std::array<double, 2> pos{};
                Diagnostics scratch;
                Reader quiet(r.file(), scratch);
                if (!digits || id > limits::kMaxNodeId || !graph.findNode(static_cast<NodeId>(id))) {
                    r.warning(ErrorCode::Schema, p, "position for a node that does not exist; ignored");
                } else if (!quiet.numbers(value, p, 2, -1e7, 1e7, pos.data())) {
                    r.warning(ErrorCode::Schema, p, "expected [x, y]; position ignored");
                } else {
                    e.nodePositions[static_cast<NodeId>(id)] = pos;
                }
            }
    }
    if (j.contains("view")) {
        const json& view = j["view"];
        if (!view.is_object()) {
            r.warning(ErrorCode::Schema, at + "/view", "expected an object; ignored");
            return;
        }
        r.unknownKeys(view, at + "/view", {"pan", "zoom"}, true);
        Diagnostics scratch;
        Reader quiet(r.file(), scratch);
        std::array<double, 2> pan{};
        if (view.contains("pan")) {
            if (quiet.numbers(view["pan"], at + "/view/pan", 2, -1e7, 1e7, pan.data())) e.pan = pan;
            else r.warning(ErrorCode::Schema, at + "/view/pan", "expected [x, y]; ignored");
        }
        double zoom = 1;
        if (view.contains("zoom")) {
            if (quiet.number(view["zoom"], at + "/view/zoom", 0.05, 20.0, zoom)) e.zoom = zoom;
            else r.warning(ErrorCode::Schema, at + "/view/zoom", "expected a number in [0.05, 20]; ignored");
        }
    }
}

// [SECTION] Writing
ordered writeParam(const ParamDef& def, const ParamValue& v) {
    switch (def.type) {
        case ParamType::Float: return v.number[0];
        case ParamType::Int: return v.asInt();
        case ParamType::Enum: return def.enumNames.at(static_cast<std::size_t>(v.asInt()));
        case ParamType::Vec2: return ordered::array({v.number[0], v.number[1]});
        case ParamType::Vec3:
            // A generic input's value with equal components reads back from one number.
            if (def.inputValue && v.number[0] == v.number[1] && v.number[1] == v.number[2]) return v.number[0];
            return ordered::array({v.number[0], v.number[1], v.number[2]});
        case ParamType::Color: return ordered::array({v.number[0], v.number[1], v.number[2]});
        case ParamType::String: return v.text;
    }
    return nullptr;
}

ordered pinRef(const PinRef& p) {
    ordered j;
    j["node"] = p.node;
    j["pin"] = p.pin;
    return j;
}

}  // namespace

PresetLoad parsePreset(std::string_view text, const std::string& fileName) {
    PresetLoad result;
    Reader r(fileName, result.diagnostics);
    if (text.size() > limits::kPresetFileBytes) {
        r.error(ErrorCode::FileTooLarge, "", "file larger than the limit of " + std::to_string(limits::kPresetFileBytes) + " bytes");
        return result;
    }
    if (const int depth = nestingDepth(text); depth > limits::kJsonDepth) {
        r.error(ErrorCode::Limit, "", "JSON nested " + std::to_string(depth) + " levels deep; the limit is " + std::to_string(limits::kJsonDepth));
        return result;
    }
    if (const std::size_t bad = invalidUtf8(text); bad != std::string_view::npos) {
        Diagnostic d = Diagnostic::error(ErrorCode::Syntax, "not UTF-8 text: invalid byte sequence").inFile(fileName);
        lineColumn(text, bad, d.line, d.column);
        result.diagnostics.push_back(std::move(d));
        return result;
    }
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        Diagnostic d = Diagnostic::error(ErrorCode::Syntax, "").inFile(fileName);
        const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
        lineColumn(text, at, d.line, d.column);
        // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line..": keep the reason.
        std::string what = e.what();
        const std::size_t colon = what.find(": ", what.find("parse error"));
        const std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
        // A complete document followed by more (a second document, garbage): say where it ends. Told by
        // parsing again without the end-of-input check (only here, on the error path), not by the text.
        DuplicateKeys firstDocument;
        if (json::sax_parse(text.begin(), text.end(), &firstDocument, json::input_format_t::json, false))
            d.message = "invalid JSON: bytes after the JSON document, from byte offset " + std::to_string(at) + " (" + reason + ")";
        else
            d.message = "invalid JSON: " + reason;
        result.diagnostics.push_back(std::move(d));
        return result;
    } catch (const json::exception& e) {
        // e.g. out_of_range 406 for 1e999; these carry no position.
        std::string what = e.what();
        const std::size_t bracket = what.find("] ");
        r.error(ErrorCode::Syntax, "", "invalid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
        return result;
    }
    // nlohmann's lexer takes a NUL byte outside a string for the end of the input and ignores what
    // follows; a raw NUL inside a string is a syntax error, so after a successful parse the first NUL
    // is where the ignored bytes begin.
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
        Diagnostic d = Diagnostic::error(ErrorCode::Syntax, "").inFile(fileName);
        lineColumn(text, nul, d.line, d.column);
        d.message = "invalid JSON: bytes after the JSON document, from byte offset " + std::to_string(nul) + " (a NUL byte, then " +
                    std::to_string(text.size() - nul - 1) + " more bytes)";
        result.diagnostics.push_back(std::move(d));
        return result;
    }
    DuplicateKeys duplicates;
    json::sax_parse(text.begin(), text.end(), &duplicates);  // the same text parsed above: no error
    for (const DuplicateKeys::Found& f : duplicates.found()) {
        // Editor state is cosmetic (a warning, as every problem there); anywhere else the file would
        // mean different things to readers that keep the first and those that keep the last.
        const bool editor = f.pointer == "/editor" || f.pointer.rfind("/editor/", 0) == 0;
        if (editor) r.warning(ErrorCode::Schema, f.pointer, "duplicate key '" + f.key + "'; the last one is used");
        else r.error(ErrorCode::Schema, f.pointer, "duplicate key '" + f.key + "'");
    }
    if (!root.is_object()) {
        r.error(ErrorCode::Schema, "", "expected a JSON object at the top level, got " + describe(root));
        return result;
    }
    r.unknownKeys(root, "", {"format", "version", "description", "nodes", "links", "settings", "editor"});
    Preset preset;
    if (!root.contains("format") || root["format"] != kPresetFormat)
        r.error(ErrorCode::Schema, "/format", "not a Relevo material: expected \"format\": \"" + std::string(kPresetFormat) + "\"");
    int version = 0;
    if (!root.contains("version")) r.error(ErrorCode::Schema, "/version", "missing 'version'");
    else if (r.integer(root["version"], "/version", 1, 1'000'000, version, ErrorCode::Schema) && version > kPresetVersion)
        r.error(ErrorCode::Schema, "/version", "made by a newer Relevo (format version " + std::to_string(version) + "; this one reads up to " +
                                std::to_string(kPresetVersion) + ")");
    if (root.contains("description")) r.string(root["description"], "/description", preset.description, 4096);

    if (!root.contains("nodes")) r.error(ErrorCode::Schema, "/nodes", "missing 'nodes'");
    else if (!root["nodes"].is_array()) r.error(ErrorCode::Schema, "/nodes", "expected an array of nodes, got " + describe(root["nodes"]));
    else if (root["nodes"].size() > limits::kNodes)
        r.error(ErrorCode::Limit, "/nodes", std::to_string(root["nodes"].size()) + " nodes; the limit is " + std::to_string(limits::kNodes));
    else
        for (std::size_t i = 0; i < root["nodes"].size(); ++i) {
            Node node;
            if (readNode(r, root["nodes"][i], "/nodes/" + std::to_string(i), node)) preset.graph.nodes.push_back(std::move(node));
        }

    if (root.contains("links")) {
        const json& links = root["links"];
        if (!links.is_array()) r.error(ErrorCode::Schema, "/links", "expected an array of links, got " + describe(links));
        else if (links.size() > limits::kLinks)
            r.error(ErrorCode::Limit, "/links", std::to_string(links.size()) + " links; the limit is " + std::to_string(limits::kLinks));
        else
            for (std::size_t i = 0; i < links.size(); ++i) {
                const std::string at = "/links/" + std::to_string(i);
                const json& l = links[i];
                if (!l.is_object()) {
                    r.error(ErrorCode::Schema, at, "expected a link object, got " + describe(l));
                    continue;
                }
                r.unknownKeys(l, at, {"from", "to"});
                Link link;
                bool ok = l.contains("from") ? readPinRef(r, l["from"], at + "/from", link.from) : (r.error(ErrorCode::Schema, at, "missing 'from'"), false);
                ok = (l.contains("to") ? readPinRef(r, l["to"], at + "/to", link.to) : (r.error(ErrorCode::Schema, at, "missing 'to'"), false)) && ok;
                if (ok) preset.graph.links.push_back(std::move(link));
            }
    }
    if (root.contains("settings")) readSettings(r, root["settings"], preset.graph.settings);
    if (root.contains("editor")) readEditor(r, root["editor"], preset.graph, preset.editor);
    if (!hasErrors(result.diagnostics)) result.preset = std::move(preset);
    return result;
}

PresetLoad loadPresetFile(const std::string& path) {
    Result<std::string> text = readFile(path, limits::kPresetFileBytes);
    if (!text) {
        PresetLoad result;
        result.diagnostics.push_back(std::move(text).error());  // its file is path
        return result;
    }
    return parsePreset(*text, path);
}

std::string serializePreset(const Preset& preset) {
    ordered root;
    root["format"] = kPresetFormat;
    root["version"] = kPresetVersion;
    if (!preset.description.empty()) root["description"] = preset.description;
    ordered nodes = ordered::array();
    for (const Node& n : preset.graph.nodes) {
        ordered node;
        node["id"] = n.id;
        node["type"] = n.type;
        ordered params = ordered::object();
        if (const NodeDef* def = findNodeDef(n.type))
            for (const ParamDef& p : def->params) {
                const ParamValue value = preset.graph.param(n, p.name);
                // Inline values only where set: a file stays as it was until the user types one.
                if (p.inputValue && value.number == p.defaultValue.number) continue;
                params[p.name] = writeParam(p, value);
            }
        node["params"] = params;
        nodes.push_back(node);
    }
    root["nodes"] = nodes;
    ordered links = ordered::array();
    for (const Link& l : preset.graph.links) {
        ordered link;
        link["from"] = pinRef(l.from);
        link["to"] = pinRef(l.to);
        links.push_back(link);
    }
    root["links"] = links;
    ordered settings;
    for (const SettingDef& d : settingDefs()) {
        const SettingValue v = d.get(preset.graph.settings);
        const std::string key(d.key);
        switch (d.type) {
            case SettingType::Number: settings[key] = v[0]; break;
            case SettingType::Integer: settings[key] = static_cast<int>(v[0]); break;
            case SettingType::Bool: settings[key] = v[0] != 0; break;
            case SettingType::Choice: {
                const SettingChoice* c = d.choiceOf(static_cast<int>(v[0]));
                settings[key] = std::string(c ? c->name : d.choices.front().name);
                break;
            }
            case SettingType::Patches:  // absent: the surface's default grid
                if (v[0] > 0) settings[key] = ordered::array({static_cast<int>(v[0]), static_cast<int>(v[1])});
                break;
            case SettingType::Direction: settings[key] = ordered::array({v[0], v[1], v[2]}); break;
        }
    }
    root["settings"] = settings;
    ordered editor;
    ordered positions = ordered::object();
    // Appended to the object's vector as they come: the ids are unique and in order already, and
    // ordered_json's operator[] would search every key so far (quadratic in the nodes).
    auto& entries = static_cast<ordered::object_t::Container&>(positions.get_ref<ordered::object_t&>());
    for (const auto& [id, pos] : preset.editor.nodePositions) entries.emplace_back(std::to_string(id), ordered::array({pos[0], pos[1]}));
    editor["nodes"] = positions;
    ordered view;
    view["pan"] = ordered::array({preset.editor.pan[0], preset.editor.pan[1]});
    view["zoom"] = preset.editor.zoom;
    editor["view"] = view;
    root["editor"] = editor;
    return root.dump(2) + "\n";
}

Status savePresetFile(const Preset& preset, const std::string& path, const AtomicWriteHooks& hooks) {
    return writeFileAtomically(path, serializePreset(preset), hooks);
}

}  // namespace relevo
