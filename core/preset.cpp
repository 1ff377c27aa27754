// Preset loading: the text checks (core/json_text.h), then the schema, every problem at its JSON
// pointer. Writing is core/preset_writer.cpp.
#include "core/preset.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/json_text.h"
#include "core/limits.h"
#include "core/node_def.h"
#include "core/mesh.h"
#include "core/settings_table.h"
#include "core/validate.h"

namespace relevo {
namespace {

using nlohmann::json;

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
            if (asWarning) warning(ErrorCode::Schema, pointer + "/" + escapePointerKey(key), message + " (ignored; it will not be saved)");
            else error(ErrorCode::Schema, pointer + "/" + escapePointerKey(key), message);
        }
    }

    bool string(const json& j, const std::string& pointer, std::string& out, std::size_t maxBytes = limits::kStringBytes) {
        if (!j.is_string()) return fail(ErrorCode::Schema, pointer, "expected string, got " + describeJson(j));
        const auto& s = j.get_ref<const std::string&>();
        if (s.size() > maxBytes) return fail(ErrorCode::Limit, pointer, "string longer than " + std::to_string(maxBytes) + " bytes");
        out = s;
        return true;
    }

    // outside: the code of a value of the right type outside [min, max] (ParamRange, or Schema for ids).
    bool integer(const json& j, const std::string& pointer, int min, int max, int& out, ErrorCode outside = ErrorCode::ParamRange) {
        const std::string range = "integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
        if (!(j.is_number_integer() || j.is_number_unsigned()))
            return fail(ErrorCode::Schema, pointer, "expected " + range + ", got " + describeJson(j));
        const bool inRange = j.is_number_unsigned()
                                 ? j.get<std::uint64_t>() <= static_cast<std::uint64_t>(max) &&
                                       static_cast<std::int64_t>(j.get<std::uint64_t>()) >= min
                                 : j.get<std::int64_t>() >= min && j.get<std::int64_t>() <= max;
        if (!inRange) return fail(outside, pointer, "expected " + range + ", got " + j.dump());
        out = j.get<int>();
        return true;
    }

    bool number(const json& j, const std::string& pointer, double min, double max, double& out) {
        if (!j.is_number()) return fail(ErrorCode::Schema, pointer, "expected number, got " + describeJson(j));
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
            return fail(ErrorCode::Schema, pointer, "expected an array of " + std::to_string(count) + " numbers, got " + describeJson(j));
        bool ok = true;
        for (int i = 0; i < count; ++i)
            ok = number(j[static_cast<std::size_t>(i)], pointer + "/" + std::to_string(i), min, max, out[i]) && ok;
        return ok;
    }

    bool boolean(const json& j, const std::string& pointer, bool& out) {
        if (!j.is_boolean()) return fail(ErrorCode::Schema, pointer, "expected true or false, got " + describeJson(j));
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
                r.error(ErrorCode::Schema, pointer, "expected one of " + choices + ", got " + describeJson(j));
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
        r.error(ErrorCode::Schema, pointer, "expected a node object, got " + describeJson(j));
        return false;
    }
    r.unknownKeys(j, pointer, {"id", "type", "muted", "params"});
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
    if (j.contains("muted")) ok = r.boolean(j["muted"], pointer + "/muted", node.muted) && ok;
    if (!j.contains("params")) return ok;
    const json& params = j["params"];
    if (!params.is_object()) {
        r.error(ErrorCode::Schema, pointer + "/params", "expected an object of parameters, got " + describeJson(params), node.id);
        return false;
    }
    for (const auto& [name, value] : params.items()) {
        const std::string at = pointer + "/params/" + escapePointerKey(name);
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
        r.error(ErrorCode::Schema, pointer, "expected {\"node\": id, \"pin\": name}, got " + describeJson(j));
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

// "mesh": the path of a mesh file (isMeshSettingValue).
bool readMeshSetting(Reader& r, const json& j, const std::string& pointer, std::string& out) {
    std::string path;
    if (!r.string(j, pointer, path)) return false;
    if (!isMeshSettingValue(path)) {
        r.error(ErrorCode::ParamRange, pointer, "expected the path of a .obj, .gltf or .glb file");
        return false;
    }
    out = std::move(path);
    return true;
}

// Every key of core/settings_table.h and "mesh", then the rules between settings once each one read.
bool readSettings(Reader& r, const json& j, MaterialSettings& s) {
    const std::string at = "/settings";
    if (!j.is_object()) {
        r.error(ErrorCode::Schema, at, "expected an object, got " + describeJson(j));
        return false;
    }
    for (const auto& [key, value] : j.items())
        if (const SettingDef* d = findSetting(key); key != "mesh" && (!d || d->key != key))
            r.error(ErrorCode::UnknownParam, at + "/" + escapePointerKey(key), "unknown key '" + key + "'");
    bool ok = true;
    for (const SettingDef& d : settingDefs())
        if (const std::string key(d.key); j.contains(key)) ok = readSetting(r, d, j[key], at + "/" + key, s) && ok;
    if (j.contains("mesh")) ok = readMeshSetting(r, j["mesh"], at + "/mesh", s.mesh) && ok;
    if (!ok) return false;
    for (const SettingProblem& p : settingsConflicts(s)) {
        r.error(ErrorCode::ParamRule, at + "/" + p.key, p.message);
        ok = false;
    }
    return ok;
}

// [SECTION] Editor state: cosmetic, so problems are warnings and the offending entry is dropped.
void readFrames(Reader& r, const json& j, const std::string& at, std::vector<CanvasFrame>& frames) {
    if (!j.is_array()) {
        r.warning(ErrorCode::Schema, at, "expected an array of frames; ignored");
        return;
    }
    // At most kEditorFrames entries are looked at, valid or not: a huge array costs one warning.
    for (std::size_t i = 0; i < std::min(j.size(), limits::kEditorFrames); ++i) {
        const std::string p = at + "/" + std::to_string(i);
        const json& f = j[i];
        Diagnostics scratch;
        Reader quiet(r.file(), scratch);
        CanvasFrame frame;
        const bool ok = f.is_object() && f.contains("rect") && quiet.numbers(f["rect"], p + "/rect", 4, -1e7, 1e7, frame.rect.data()) &&
                        frame.rect[0] < frame.rect[2] && frame.rect[1] < frame.rect[3] &&
                        (!f.contains("color") || quiet.numbers(f["color"], p + "/color", 3, 0.0, 1.0, frame.color.data())) &&
                        (!f.contains("title") || quiet.string(f["title"], p + "/title", frame.title, 64));
        if (ok) frames.push_back(std::move(frame));
        else r.warning(ErrorCode::Schema, p, "expected {\"title\": text, \"color\": [r, g, b] in [0, 1], \"rect\": [x0, y0, x1, y1]}; frame ignored");
    }
    if (j.size() > limits::kEditorFrames)
        r.warning(ErrorCode::Limit, at, "more than " + std::to_string(limits::kEditorFrames) + " frames; the rest ignored");
}

// Node groups: a malformed group is dropped; a member that is not a node of the graph or is in an
// earlier group, or a pin that is not one of the group's nodes' pins, is dropped from its group.
void readGroups(Reader& r, const json& j, const std::string& at, const Graph& graph, std::vector<NodeGroup>& groups) {
    if (!j.is_array()) {
        r.warning(ErrorCode::Schema, at, "expected an array of groups; ignored");
        return;
    }
    for (std::size_t i = 0; i < std::min(j.size(), limits::kEditorGroups); ++i) {
        const std::string p = at + "/" + std::to_string(i);
        const json& g = j[i];
        Diagnostics scratch;
        Reader quiet(r.file(), scratch);
        NodeGroup group;
        if (!g.is_object() || !g.contains("nodes") || !g["nodes"].is_array() || g["nodes"].size() > limits::kNodes ||
            (g.contains("name") && (!quiet.string(g["name"], p + "/name", group.name, 64) || group.name.empty()))) {
            r.warning(ErrorCode::Schema, p, "expected {\"name\": text, \"nodes\": [ids], \"inputs\": [pins], \"outputs\": [pins]}; group ignored");
            continue;
        }
        r.unknownKeys(g, p, {"name", "nodes", "inputs", "outputs"}, true);
        const json& ids = g["nodes"];
        for (std::size_t k = 0; k < ids.size(); ++k) {
            const json& id = ids[k];
            const bool isNode = id.is_number_integer() && id.get<long long>() >= 1 && id.get<long long>() <= limits::kMaxNodeId &&
                                graph.findNode(static_cast<NodeId>(id.get<long long>()));
            if (!isNode) r.warning(ErrorCode::Schema, p + "/nodes/" + std::to_string(k), "not the id of a node; ignored");
            else if (const NodeId n = static_cast<NodeId>(id.get<long long>()); std::any_of(groups.begin(), groups.end(), [&](const NodeGroup& o) { return o.nodes.count(n) > 0; }))
                r.warning(ErrorCode::Schema, p + "/nodes/" + std::to_string(k), "node " + std::to_string(n) + " is in an earlier group; ignored here");
            else group.nodes.insert(n);
        }
        for (int side = 0; side < 2; ++side) {
            const char* key = side == 0 ? "inputs" : "outputs";
            if (!g.contains(key)) continue;
            const json& pins = g[key];
            if (!pins.is_array() || pins.size() > limits::kLinks) {
                r.warning(ErrorCode::Schema, p + "/" + key, "expected an array of pins; ignored");
                continue;
            }
            for (std::size_t k = 0; k < pins.size(); ++k) {
                PinRef pin;
                const std::string pp = p + "/" + key + "/" + std::to_string(k);
                const Node* n = readPinRef(quiet, pins[k], pp, pin) ? graph.findNode(pin.node) : nullptr;
                const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
                if (def && group.nodes.count(pin.node) && (side == 0 ? def->inputIndex(pin.pin) : def->outputIndex(pin.pin)) >= 0)
                    (side == 0 ? group.inputs : group.outputs).push_back(pin);
                else
                    r.warning(ErrorCode::Schema, pp, std::string("not an ") + (side == 0 ? "input" : "output") + " of one of the group's nodes; ignored");
            }
        }
        if (group.nodes.empty()) r.warning(ErrorCode::Schema, p, "the group has no nodes; ignored");
        else groups.push_back(std::move(group));
    }
    if (j.size() > limits::kEditorGroups)
        r.warning(ErrorCode::Limit, at, "more than " + std::to_string(limits::kEditorGroups) + " groups; the rest ignored");
}

void readEditor(Reader& r, const json& j, const Graph& graph, EditorState& e) {
    const std::string at = "/editor";
    if (!j.is_object()) {
        r.warning(ErrorCode::Schema, at, "expected an object, got " + describeJson(j) + "; editor state ignored");
        return;
    }
    r.unknownKeys(j, at, {"nodes", "collapsed", "frames", "groups", "view"}, true);
    if (j.contains("frames")) readFrames(r, j["frames"], at + "/frames", e.frames);
    if (j.contains("groups")) readGroups(r, j["groups"], at + "/groups", graph, e.groups);
    if (j.contains("collapsed")) {
        const json& collapsed = j["collapsed"];
        if (!collapsed.is_array()) r.warning(ErrorCode::Schema, at + "/collapsed", "expected an array of node ids; ignored");
        else if (collapsed.size() > limits::kNodes)
            r.warning(ErrorCode::Limit, at + "/collapsed", "more entries than a graph has nodes; ignored");
        else
            for (std::size_t i = 0; i < collapsed.size(); ++i) {
                const json& id = collapsed[i];
                if (id.is_number_integer() && id.get<long long>() >= 1 && id.get<long long>() <= limits::kMaxNodeId &&
                    graph.findNode(static_cast<NodeId>(id.get<long long>())))
                    e.collapsed.insert(static_cast<NodeId>(id.get<long long>()));
                else
                    r.warning(ErrorCode::Schema, at + "/collapsed/" + std::to_string(i), "not the id of a node; ignored");
            }
    }
    if (j.contains("nodes")) {
        const json& nodes = j["nodes"];
        if (!nodes.is_object()) r.warning(ErrorCode::Schema, at + "/nodes", "expected an object of node positions; ignored");
        else
            for (const auto& [key, value] : nodes.items()) {
                const std::string p = at + "/nodes/" + escapePointerKey(key);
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

}  // namespace

PresetLoad parsePreset(std::string_view text, const std::string& fileName) {
    PresetLoad result;
    Reader r(fileName, result.diagnostics);
    if (text.size() > limits::kPresetFileBytes) {
        r.error(ErrorCode::FileTooLarge, "", "file larger than the limit of " + std::to_string(limits::kPresetFileBytes) + " bytes");
        return result;
    }
    if (const int depth = jsonNestingDepth(text); depth > limits::kJsonDepth) {
        r.error(ErrorCode::Limit, "", "JSON nested " + std::to_string(depth) + " levels deep; the limit is " + std::to_string(limits::kJsonDepth));
        return result;
    }
    if (const std::size_t bad = firstInvalidUtf8(text); bad != std::string_view::npos) {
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
        if (documentThenMore(text))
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
    for (const DuplicateKey& f : duplicateKeys(text)) {  // the same text parsed above: no error
        // Editor state is cosmetic (a warning, as every problem there); anywhere else the file would
        // mean different things to readers that keep the first and those that keep the last.
        const bool editor = f.pointer == "/editor" || f.pointer.rfind("/editor/", 0) == 0;
        if (editor) r.warning(ErrorCode::Schema, f.pointer, "duplicate key '" + f.key + "'; the last one is used");
        else r.error(ErrorCode::Schema, f.pointer, "duplicate key '" + f.key + "'");
    }
    if (!root.is_object()) {
        r.error(ErrorCode::Schema, "", "expected a JSON object at the top level, got " + describeJson(root));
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
    else if (!root["nodes"].is_array()) r.error(ErrorCode::Schema, "/nodes", "expected an array of nodes, got " + describeJson(root["nodes"]));
    else if (root["nodes"].size() > limits::kNodes)
        r.error(ErrorCode::Limit, "/nodes", std::to_string(root["nodes"].size()) + " nodes; the limit is " + std::to_string(limits::kNodes));
    else
        for (std::size_t i = 0; i < root["nodes"].size(); ++i) {
            Node node;
            if (readNode(r, root["nodes"][i], "/nodes/" + std::to_string(i), node)) preset.graph.nodes.push_back(std::move(node));
        }

    if (root.contains("links")) {
        const json& links = root["links"];
        if (!links.is_array()) r.error(ErrorCode::Schema, "/links", "expected an array of links, got " + describeJson(links));
        else if (links.size() > limits::kLinks)
            r.error(ErrorCode::Limit, "/links", std::to_string(links.size()) + " links; the limit is " + std::to_string(limits::kLinks));
        else
            for (std::size_t i = 0; i < links.size(); ++i) {
                const std::string at = "/links/" + std::to_string(i);
                const json& l = links[i];
                if (!l.is_object()) {
                    r.error(ErrorCode::Schema, at, "expected a link object, got " + describeJson(l));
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

}  // namespace relevo
