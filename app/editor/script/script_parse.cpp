// Parsing and checking a script against the action table; the table's help text.

#include "app/editor/script/script_actions.h"
#include "core/atomic_file.h"

namespace relevo::editor {
namespace {

using json = nlohmann::json;

bool isPoint(const json& j) { return j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number(); }

bool checkField(const json& j, Field kind) {
    auto all = [&](auto&& test) {
        for (const json& e : j)
            if (!test(e)) return false;
        return true;
    };
    switch (kind) {
        case Field::String: return j.is_string();
        case Field::Number: return j.is_number();
        case Field::Int: return j.is_number_integer();
        case Field::Point: return isPoint(j);
        case Field::Pin: return isPin(j);
        case Field::Ids: return j.is_array() && all([](const json& e) { return e.is_number_integer(); });
        case Field::Strings: return j.is_array() && !j.empty() && all([](const json& e) { return e.is_string(); });
        case Field::Bool: return j.is_boolean();
        case Field::Any: return true;
    }
    return false;
}

const char* fieldName(Field kind) {
    switch (kind) {
        case Field::String: return "a string";
        case Field::Number: return "a number";
        case Field::Int: return "an integer";
        case Field::Point: return "[x, y]";
        case Field::Pin: return "[node id, \"pin\"]";
        case Field::Ids: return "an array of node ids";
        case Field::Strings: return "a non-empty array of strings";
        case Field::Bool: return "true or false";
        case Field::Any: return "a value";
    }
    return "";
}

const ScriptActionDef* findAction(const std::string& name) {
    for (const ScriptActionDef& a : scriptActions())
        if (name == a.name) return &a;
    return nullptr;
}

}  // namespace

bool isPin(const json& j) { return j.is_array() && j.size() == 2 && j[0].is_number_integer() && j[1].is_string(); }
PinRef pinOf(const json& j) { return {j[0].get<int>(), j[1].get<std::string>()}; }
CanvasPoint pointOf(const json& j) { return {j[0].get<double>(), j[1].get<double>()}; }

const std::vector<ScriptActionDef>& scriptActions() {
    static const std::vector<ScriptActionDef> table = [] {
        std::vector<ScriptActionDef> all;
        for (auto group : {canvasActions, editActions, sessionActions, previewActions})
            for (ScriptActionDef& a : group()) all.push_back(std::move(a));
        // "expect" takes the fields of the expectation table.
        ScriptActionDef expect{"expect", {}, "check the editor's state; fails the script otherwise", nullptr};
        for (const Expectation& e : expectations()) expect.fields.push_back({e.field, e.kind, false});
        expect.start = [](ScriptSteps& s, const json& j) {
            s.then([&s, j](ScriptHost& h) {
                for (const Expectation& e : expectations())
                    if (j.contains(e.field))
                        if (const std::string m = e.check(h, j[e.field]); !m.empty()) return s.fail(m);
            });
        };
        all.push_back(std::move(expect));
        return all;
    }();
    return table;
}

std::string scriptActionSummary() {
    std::string out;
    for (const ScriptActionDef& a : scriptActions()) {
        out += "  " + std::string(a.name);
        for (const FieldSpec& f : a.fields) out += std::string(" ") + (f.required ? "" : "[") + f.name + (f.required ? "" : "]");
        out += ": " + a.help + "\n";
    }
    return out;
}

Result<Script> parseScript(const std::string& text, const std::string& file) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::exception& e) {  // a syntax error, or a number out of range (1e999)
        return Diagnostic::error(ErrorCode::Syntax, std::string("not valid JSON: ") + e.what()).inFile(file);
    }
    if (root.is_object() && root.contains("actions")) root = root["actions"];
    if (!root.is_array()) return Diagnostic::error(ErrorCode::Schema, "expected a JSON array of actions (or {\"actions\": [...]})").inFile(file);
    Script script{file, {}};
    for (std::size_t i = 0; i < root.size(); ++i) {
        const std::string at = "/" + std::to_string(i);
        const json& a = root[i];
        auto fail = [&](const std::string& pointer, const std::string& message) -> Result<Script> {
            return Diagnostic::error(ErrorCode::Schema, message).at(pointer).inFile(file);
        };
        if (!a.is_object()) return fail(at, "expected an action object");
        if (!a.contains("action") || !a["action"].is_string()) return fail(at + "/action", "missing \"action\" (a string)");
        const std::string name = a["action"].get<std::string>();
        const ScriptActionDef* spec = findAction(name);
        if (!spec) return fail(at + "/action", "unknown action '" + name + "'");
        for (const auto& [key, value] : a.items()) {
            if (key == "action" || key == "comment") continue;
            const FieldSpec* field = nullptr;
            for (const FieldSpec& f : spec->fields)
                if (key == f.name) field = &f;
            if (!field) return fail(at + "/" + key, "unknown field '" + key + "' for " + name);
            if (!checkField(value, field->kind)) return fail(at + "/" + key, std::string("expected ") + fieldName(field->kind));
        }
        for (const FieldSpec& f : spec->fields)
            if (f.required && !a.contains(f.name)) return fail(at, name + " needs \"" + f.name + "\"");
        if (spec->check)
            if (const auto problem = spec->check(a)) return fail(at + problem->first, problem->second);
        script.actions.push_back({name, at, a});
    }
    return script;
}

Result<Script> loadScript(const std::string& path) {
    Result<std::string> text = readFile(path, std::size_t(16) << 20);
    if (!text) return std::move(text).error();
    return parseScript(*text, path);
}

}  // namespace relevo::editor
