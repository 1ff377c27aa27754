// Scripted input: parsing and checking the action list, and playing it as synthetic input frames.
#include "app/editor/script.h"

#include <GLFW/glfw3.h>

#include <fstream>
#include <map>
#include <sstream>

#include "app/editor/document.h"
#include "app/editor/inspector_panel.h"
#include "app/editor/node_canvas.h"
#include "core/node_def.h"
#include "core/settings_table.h"

namespace relevo::editor {
namespace {

using json = nlohmann::json;

enum class Field { String, Number, Int, Point, Pin, Ids, Strings, Bool, Any };
struct FieldSpec {
    const char* name;
    Field kind;
    bool required;
};
struct ActionSpec {
    const char* name;
    std::vector<FieldSpec> fields;
    const char* help;
};

const char* setSettingHelp();  // from the settings table

const std::vector<ActionSpec>& actionSpecs() {
    static const std::vector<ActionSpec> specs{
        {"add_node", {{"type", Field::String, true}, {"at", Field::Point, true}}, "Tab at the canvas point `at`, type `type`, Enter"},
        {"link", {{"from", Field::Pin, true}, {"to", Field::Pin, true}, {"expect_refused", Field::Bool, false}, {"reason", Field::String, false}},
         "drag from output pin [id, name] to input pin; expect_refused: the link must be refused (reason: text it contains)"},
        {"drag_link_to_empty",
         {{"from", Field::Pin, false}, {"to", Field::Pin, false}, {"at", Field::Point, true}, {"type", Field::String, true}},
         "drag from an output (from) or unlinked input (to) to the empty canvas point `at`, pick `type` in the add menu"},
        {"detach", {{"input", Field::Pin, true}, {"at", Field::Point, false}}, "drag a link off an input onto empty canvas"},
        {"move", {{"node", Field::Int, true}, {"by", Field::Point, true}}, "drag a node (and the selection it is in) by [dx, dy] canvas units"},
        {"click", {{"node", Field::Int, true}, {"shift", Field::Bool, false}}, "click a node's title (shift: add to the selection)"},
        {"box_select", {{"from", Field::Point, true}, {"to", Field::Point, true}}, "drag a selection box between two canvas points"},
        {"select", {{"nodes", Field::Ids, true}}, "set the selection"},
        {"set_param", {{"node", Field::Int, true}, {"param", Field::String, true}, {"value", Field::Any, true}},
         "the inspector's edit of one parameter (number, [x, y(, z)], enum name or index, string)"},
        {"begin_drag", {{"node", Field::Int, true}, {"param", Field::String, true}}, "start dragging a parameter's slider"},
        {"drag", {{"value", Field::Any, true}}, "the dragged slider's value now"},
        {"end_drag", {}, "release the slider: the drag is one undo step"},
        {"set_setting", {{"setting", Field::String, true}, {"value", Field::Any, true}}, setSettingHelp()},
        {"key", {{"keys", Field::String, true}}, "press a key combination, e.g. \"ctrl+shift+z\", \"tab\", \"f\", \"home\""},
        {"menu", {{"path", Field::Strings, true}}, "click a menu item, e.g. [\"Edit\", \"Undo\"]"},
        {"undo", {}, "Ctrl+Z"},
        {"redo", {}, "Ctrl+Shift+Z"},
        {"copy", {}, "Ctrl+C"},
        {"cut", {}, "Ctrl+X"},
        {"paste", {{"at", Field::Point, false}}, "Ctrl+V (with the mouse at `at`)"},
        {"duplicate", {}, "Ctrl+D"},
        {"delete", {}, "Delete"},
        {"select_all", {}, "Ctrl+A"},
        {"frame_all", {}, "Home"},
        {"frame_selection", {}, "F"},
        {"save", {{"path", Field::String, false}}, "save the preset (to path, or to its file)"},
        {"screenshot", {{"path", Field::String, true}}, "save the window as a PNG after this frame"},
        {"frames", {{"count", Field::Int, true}}, "let count frames pass"},
        {"new", {}, "File > New (through the unsaved-changes prompt when there are changes)"},
        {"open", {{"path", Field::String, true}}, "open a preset as the file browser's Open does (prompting first when there are unsaved changes)"},
        {"open_recent", {{"index", Field::Int, true}}, "File > Open Recent's entry index (0: newest)"},
        {"drop", {{"paths", Field::Strings, true}}, "files dropped onto the window: a preset opens, an image adds an image_height node"},
        {"confirm", {{"choice", Field::String, true}}, "answer the unsaved-changes prompt: save, discard or cancel (waits for it)"},
        {"recover", {{"accept", Field::Bool, true}}, "answer the start-up recovery prompt: recover the autosaved work or discard it (waits for it)"},
        {"close", {}, "close the window (as its close button; prompts when there are unsaved changes)"},
        {"export_glsl", {{"dir", Field::String, true}}, "File > Export GLSL into dir (what relevo export writes)"},
        {"export_maps", {{"path", Field::String, true}, {"normal", Field::String, false}, {"size", Field::Int, false}},
         "File > Export baked maps (what relevo bake writes; size default 1024)"},
        {"wait_preview", {{"seconds", Field::Number, false}, {"path", Field::String, false}},
         "wait (up to seconds, default 120) until the preview shows the graph or shows its error; with path (interpreted, compiled), drawn by that path"},
        {"save_preview", {{"path", Field::String, true}, {"viewport", Field::String, false}},
         "write a preview viewport's image (tess, pom or difference; default tess) as a PNG"},
        {"preview", {{"wireframe", Field::Bool, false}, {"difference", Field::Bool, false}, {"reset", Field::Bool, false},
                     {"rotate", Field::Point, false}, {"zoom", Field::Number, false}, {"pan", Field::Point, false}},
         "preview controls: wireframe, difference view, reset camera, rotate [daz, del] degrees, zoom factor, pan [dx, dy]"},
        {"thumbnails", {{"enabled", Field::Bool, false}, {"node", Field::Int, false}, {"show", Field::Bool, false}, {"budget", Field::Int, false}},
         "per-node previews: globally on/off, one node's on/off, renders per frame"},
        {"wait_thumbnails", {{"seconds", Field::Number, false}, {"node", Field::Int, false}},
         "wait (up to seconds, default 120) until every node preview (or node's) is up to date"},
        {"preset_browser", {{"open", Field::Bool, false}}, "show (or hide) the preset browser"},
        {"simulate_context_loss", {}, "make the next frame see a GPU reset of the OpenGL context (as glGetGraphicsResetStatus would report)"},
        {"expect",
         {{"badge", Field::Int, false}, {"no_badge", Field::Int, false}, {"preview_older", Field::Bool, false},
          {"path", Field::String, false}, {"recent", Field::Strings, false}, {"prompt", Field::String, false},
          {"max_thumbnail_uploads_per_frame", Field::Int, false}, {"thumbnails_pending", Field::Int, false},
          {"thumbnail", Field::Int, false}, {"no_thumbnail", Field::Int, false}, {"recovery_file", Field::Bool, false},
          {"nodes", Field::Int, false}, {"links", Field::Int, false}, {"selected", Field::Ids, false}, {"can_undo", Field::Bool, false},
          {"can_redo", Field::Bool, false}, {"history", Field::Int, false}, {"dirty", Field::Bool, false},
          {"link", Field::Any, false}, {"no_link", Field::Any, false}, {"param", Field::Any, false},
          {"preview_threaded", Field::Bool, false}, {"preview_path", Field::String, false}, {"compiling", Field::Bool, false},
          {"frames_during_last_update", Field::Int, false},
          {"context_resets", Field::Int, false}},
         "check the editor's state; fails the script otherwise"},
    };
    return specs;
}

bool isPoint(const json& j) { return j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number(); }
bool isPin(const json& j) { return j.is_array() && j.size() == 2 && j[0].is_number_integer() && j[1].is_string(); }

bool checkField(const json& j, Field kind) {
    switch (kind) {
        case Field::String: return j.is_string();
        case Field::Number: return j.is_number();
        case Field::Int: return j.is_number_integer();
        case Field::Point: return isPoint(j);
        case Field::Pin: return isPin(j);
        case Field::Ids:
            if (!j.is_array()) return false;
            for (const json& e : j)
                if (!e.is_number_integer()) return false;
            return true;
        case Field::Strings:
            if (!j.is_array() || j.empty()) return false;
            for (const json& e : j)
                if (!e.is_string()) return false;
            return true;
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

PinRef pinOf(const json& j) { return {j[0].get<int>(), j[1].get<std::string>()}; }
CanvasPoint pointOf(const json& j) { return {j[0].get<double>(), j[1].get<double>()}; }

std::optional<int> keyCode(const std::string& name) {
    static const std::map<std::string, int> named{
        {"tab", GLFW_KEY_TAB},         {"enter", GLFW_KEY_ENTER},   {"return", GLFW_KEY_ENTER},   {"escape", GLFW_KEY_ESCAPE},
        {"esc", GLFW_KEY_ESCAPE},      {"delete", GLFW_KEY_DELETE}, {"backspace", GLFW_KEY_BACKSPACE}, {"home", GLFW_KEY_HOME},
        {"space", GLFW_KEY_SPACE},     {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},      {"left", GLFW_KEY_LEFT},
        {"right", GLFW_KEY_RIGHT},     {"f1", GLFW_KEY_F1},         {"end", GLFW_KEY_END}};
    if (auto it = named.find(name); it != named.end()) return it->second;
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
    return std::nullopt;
}

// "ctrl+shift+z" → modifiers and key; nullopt when malformed.
struct Combo {
    bool ctrl = false, shift = false, alt = false;
    int key = 0;
};
std::optional<Combo> parseCombo(const std::string& text) {
    Combo c;
    std::stringstream ss(text);
    std::string part;
    bool haveKey = false;
    while (std::getline(ss, part, '+')) {
        for (char& ch : part) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        if (part == "ctrl" || part == "control" || part == "cmd") c.ctrl = true;
        else if (part == "shift") c.shift = true;
        else if (part == "alt") c.alt = true;
        else if (auto k = keyCode(part); k && !haveKey) {
            c.key = *k;
            haveKey = true;
        } else return std::nullopt;
    }
    if (!haveKey) return std::nullopt;
    return c;
}

// A parameter value from JSON, shaped by the parameter's definition.
std::optional<ParamValue> paramFromJson(const ParamDef& def, const json& j) {
    ParamValue v;
    v.type = def.type;
    const int n = componentCount(def.type);
    if (def.type == ParamType::String) {
        if (!j.is_string()) return std::nullopt;
        v.text = j.get<std::string>();
        return v;
    }
    if (def.type == ParamType::Enum && j.is_string()) {
        for (std::size_t i = 0; i < def.enumNames.size(); ++i)
            if (def.enumNames[i] == j.get<std::string>()) {
                v.number[0] = double(i);
                return v;
            }
        return std::nullopt;
    }
    if ((n == 1 || (def.inputValue && def.type == ParamType::Vec3)) && j.is_number()) {  // a generic input's value: one number
        v.number.fill(0.0);
        for (int i = 0; i < n; ++i) v.number[static_cast<std::size_t>(i)] = j.get<double>();
        return v;
    }
    if (j.is_array() && static_cast<int>(j.size()) == n) {
        for (int i = 0; i < n; ++i) {
            if (!j[static_cast<std::size_t>(i)].is_number()) return std::nullopt;
            v.number[static_cast<std::size_t>(i)] = j[static_cast<std::size_t>(i)].get<double>();
        }
        return v;
    }
    return std::nullopt;
}

// The inspector's edit of one setting (core/settings_table.h, by its script name or JSON key): the
// value's type must fit; out of its range it is clamped by the edit as a widget's would be.
bool applySetting(MaterialSettings& s, const std::string& name, const json& j, std::string& error) {
    const SettingDef* d = findSetting(name);
    if (!d) {
        error = "no setting '" + name + "'";
        return false;
    }
    const auto v = settingValueFromJson(*d, j, error);
    if (!v) return false;
    d->set(s, *v);
    return true;
}

const char* setSettingHelp() {
    static const std::string help = [] {
        std::string out = "material setting (clamped into its range, as the inspector's widget):";
        for (const SettingDef& d : settingDefs()) {
            out += (d.key == settingDefs().front().key ? " " : ", ") + std::string(d.scriptName);
            if (d.type == SettingType::Choice) {
                out += " (";
                for (const SettingChoice& c : d.choices) out += (&c == &d.choices.front() ? "" : "|") + std::string(c.name);
                out += ")";
            } else if (d.type == SettingType::Patches) {
                out += " ([U, V])";
            } else if (d.type == SettingType::Direction) {
                out += " ([x, y, z])";
            }
        }
        return out;
    }();
    return help.c_str();
}

}  // namespace

std::string scriptActionSummary() {
    std::string out;
    for (const ActionSpec& a : actionSpecs()) {
        out += "  " + std::string(a.name);
        for (const FieldSpec& f : a.fields) out += std::string(" ") + (f.required ? "" : "[") + f.name + (f.required ? "" : "]");
        out += ": " + std::string(a.help) + "\n";
    }
    return out;
}

std::optional<Script> parseScript(const std::string& text, const std::string& file, std::string& error) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        error = file + ": error: not valid JSON: " + e.what();
        return std::nullopt;
    }
    if (root.is_object() && root.contains("actions")) root = root["actions"];
    if (!root.is_array()) {
        error = file + ": error: expected a JSON array of actions (or {\"actions\": [...]})";
        return std::nullopt;
    }
    Script script{file, {}};
    for (std::size_t i = 0; i < root.size(); ++i) {
        const std::string at = "/" + std::to_string(i);
        const json& a = root[i];
        auto fail = [&](const std::string& pointer, const std::string& message) {
            error = file + ":" + pointer + ": error: " + message;
            return std::nullopt;
        };
        if (!a.is_object()) return fail(at, "expected an action object");
        if (!a.contains("action") || !a["action"].is_string()) return fail(at + "/action", "missing \"action\" (a string)");
        const std::string name = a["action"].get<std::string>();
        const ActionSpec* spec = nullptr;
        for (const ActionSpec& s : actionSpecs())
            if (name == s.name) spec = &s;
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
        if (name == "key" && !parseCombo(a["keys"].get<std::string>())) return fail(at + "/keys", "unknown key combination");
        if (name == "drag_link_to_empty" && a.contains("from") == a.contains("to"))
            return fail(at, "drag_link_to_empty needs exactly one of \"from\" (an output) and \"to\" (an input)");
        if (name == "frames" && (a["count"].get<int>() < 0 || a["count"].get<int>() > 10000)) return fail(at + "/count", "expected 0 to 10000");
        script.actions.push_back({name, at, a});
    }
    return script;
}

std::optional<Script> loadScript(const std::string& path, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = path + ": error: cannot read the script";
        return std::nullopt;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    return parseScript(ss.str(), path, error);
}

void SyntheticInput::apply(ImGuiIO& io) {
    io.MousePos = mouse;
    for (int i = 0; i < 3; ++i) io.MouseDown[i] = buttons[i];
    for (bool& k : io.KeysDown) k = false;
    for (int k : keys) io.KeysDown[k] = true;
    io.KeysDown[GLFW_KEY_LEFT_CONTROL] = ctrl;
    io.KeysDown[GLFW_KEY_LEFT_SHIFT] = shift;
    io.KeysDown[GLFW_KEY_LEFT_ALT] = alt;
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    io.KeyAlt = alt;
    io.KeySuper = false;
    if (!chars.empty()) io.AddInputCharactersUTF8(chars.c_str());
    chars.clear();
    io.MouseWheel = wheel;
    wheel = 0;
}

// [SECTION] Playing
void ScriptRunner::fail(const std::string& message) {
    if (!error_.empty()) return;
    error_ = script_.file + ":" + (current_ ? current_->pointer : std::string()) + ": error: " +
             (current_ ? current_->name + ": " : std::string()) + message;
    steps_.clear();
    finished_ = true;
}

void ScriptRunner::beforeFrame(ScriptHost& host) {
    if (finished_) return;
    if (!started_) {
        started_ = true;
        const ImVec2 a = host.canvas().regionMin(), b = host.canvas().regionMax();
        host.input().mouse = {(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f};
        idle(2);  // let the layout settle before the first action
    }
    while (steps_.empty()) {
        if (next_ >= script_.actions.size()) {
            finished_ = true;
            return;
        }
        current_ = &script_.actions[next_++];
        start(*current_, host);
        if (finished_) return;
    }
    Step step = std::move(steps_.front());
    steps_.pop_front();
    step(host);
}

void ScriptRunner::hostStep(const std::string& name, const nlohmann::json& action, int waited, bool front) {
    Step step = [this, name, action, waited](ScriptHost& h) {
        std::string error;
        switch (h.hostAction(name, action, waited, error)) {
            case ScriptHost::ActionResult::Done: return;
            case ScriptHost::ActionResult::Failed: return fail(error);
            case ScriptHost::ActionResult::Wait: return hostStep(name, action, waited + 1, true);
        }
    };
    if (front) steps_.push_front(std::move(step));
    else steps_.push_back(std::move(step));
}

void ScriptRunner::idle(int frames) {
    for (int i = 0; i < frames; ++i) steps_.push_back([](ScriptHost&) {});
}

void ScriptRunner::keys(const std::string& text) {
    const Combo c = *parseCombo(text);
    steps_.push_back([c](ScriptHost& h) {
        SyntheticInput& in = h.input();
        in.ctrl = c.ctrl;
        in.shift = c.shift;
        in.alt = c.alt;
        in.keys = {c.key};
    });
    steps_.push_back([](ScriptHost& h) {
        SyntheticInput& in = h.input();
        in.keys.clear();
        in.ctrl = in.shift = in.alt = false;
    });
    idle();
}

void ScriptRunner::moveTo(std::function<std::optional<ImVec2>(ScriptHost&)> where, const std::string& what) {
    steps_.push_back([this, where, what](ScriptHost& h) {
        const auto p = where(h);
        if (!p) return fail("cannot find " + what);
        const ImVec2 a = h.canvas().regionMin(), b = h.canvas().regionMax();
        if (p->x < a.x || p->y < a.y || p->x >= b.x || p->y >= b.y)
            return fail(what + " is outside the visible canvas (frame the view first)");
        h.input().mouse = *p;
    });
}

void ScriptRunner::dragTo(std::function<std::optional<ImVec2>(ScriptHost&)> where, const std::string& what, int frames) {
    // Intermediate positions so the handlers see a real drag, then the end point.
    for (int i = 1; i <= frames; ++i) {
        steps_.push_back([this, where, what, i, frames](ScriptHost& h) {
            const auto p = where(h);
            if (!p) return fail("cannot find " + what);
            SyntheticInput& in = h.input();
            const float t = float(i) / float(frames);
            in.mouse = {in.mouse.x + (p->x - in.mouse.x) * t, in.mouse.y + (p->y - in.mouse.y) * t};
            if (i == frames) in.mouse = *p;
        });
    }
}

void ScriptRunner::mouseButton(int button, bool down) {
    steps_.push_back([button, down](ScriptHost& h) { h.input().buttons[button] = down; });
}

void ScriptRunner::typeAndEnter(const std::string& text) {
    idle();
    steps_.push_back([text](ScriptHost& h) { h.input().chars = text; });
    idle();
    steps_.push_back([](ScriptHost& h) { h.input().keys = {GLFW_KEY_ENTER}; });
    steps_.push_back([](ScriptHost& h) { h.input().keys.clear(); });
    idle();
}

void ScriptRunner::ensureMouseOnCanvas() {
    steps_.push_back([](ScriptHost& h) {
        const ImVec2 a = h.canvas().regionMin(), b = h.canvas().regionMax();
        ImVec2& m = h.input().mouse;
        if (m.x < a.x || m.y < a.y || m.x >= b.x || m.y >= b.y) m = {(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f};
    });
}

void ScriptRunner::expectNewNode(const std::string& type) {
    steps_.push_back([this, type](ScriptHost& h) {
        const auto& nodes = h.document().graph().nodes;
        if (nodes.size() != nodesBefore_ + 1 || nodes.back().type != type)
            fail("the add-node menu did not add a '" + type + "' node" +
                 (h.canvas().lastRefusal().empty() ? std::string() : ": " + h.canvas().lastRefusal()));
    });
}

void ScriptRunner::clickMenu(const std::vector<std::string>& path) {
    std::string key;
    for (std::size_t i = 0; i < path.size(); ++i) {
        key += (i ? "/" : "") + path[i];
        steps_.push_back([this, key](ScriptHost& h) {
            const auto r = h.menuRect(key);
            if (!r) return fail("no menu item '" + key + "' is showing");
            h.input().mouse = {(r->first.x + r->second.x) * 0.5f, (r->first.y + r->second.y) * 0.5f};
        });
        idle();
        mouseButton(0, true);
        mouseButton(0, false);
        idle(2);
    }
}

void ScriptRunner::start(const ScriptAction& action, ScriptHost& host) {
    const json& j = action.json;
    const std::string& a = action.name;
    auto pinPos = [](PinRef pin, bool input) {
        return [pin, input](ScriptHost& h) { return h.canvas().pinScreen(pin, input); };
    };
    auto canvasPos = [](CanvasPoint p) { return [p](ScriptHost& h) { return std::optional<ImVec2>(h.canvas().toScreen(p)); }; };
    auto pinName = [](const PinRef& p) { return "pin " + std::to_string(p.node) + "." + p.pin; };

    if (a == "frames") idle(j["count"].get<int>());
    else if (a == "add_node") {
        const std::string type = j["type"].get<std::string>();
        nodesBefore_ = host.document().graph().nodes.size();
        moveTo(canvasPos(pointOf(j["at"])), "canvas point");
        idle();
        keys("tab");
        typeAndEnter(type);
        expectNewNode(type);
    } else if (a == "link") {
        const PinRef from = pinOf(j["from"]), to = pinOf(j["to"]);
        const bool refused = j.value("expect_refused", false);
        const std::string reason = j.value("reason", std::string());
        moveTo(pinPos(from, false), "output " + pinName(from));
        mouseButton(0, true);
        dragTo(pinPos(to, true), "input " + pinName(to), 3);
        idle();
        mouseButton(0, false);
        idle();
        steps_.push_back([this, from, to, refused, reason](ScriptHost& h) {
            bool linked = false;
            for (const Link& l : h.document().graph().links) linked |= l.from == from && l.to == to;
            const std::string why = h.canvas().lastRefusal();
            if (refused && linked) return fail("expected the link to be refused, but it was made");
            if (!refused && !linked) return fail("the link was not made" + (why.empty() ? std::string() : ": " + why));
            if (refused && why.find(reason) == std::string::npos)
                return fail("refused with \"" + why + "\", expected a reason containing \"" + reason + "\"");
        });
    } else if (a == "drag_link_to_empty") {
        const bool fromOutput = j.contains("from");
        const PinRef pin = pinOf(fromOutput ? j["from"] : j["to"]);
        const std::string type = j["type"].get<std::string>();
        nodesBefore_ = host.document().graph().nodes.size();
        moveTo(pinPos(pin, !fromOutput), pinName(pin));
        mouseButton(0, true);
        dragTo(canvasPos(pointOf(j["at"])), "canvas point", 3);
        mouseButton(0, false);
        idle(2);
        typeAndEnter(type);
        expectNewNode(type);
        steps_.push_back([this, pin, fromOutput](ScriptHost& h) {
            const NodeId created = h.document().graph().nodes.back().id;
            bool linked = false;
            for (const Link& l : h.document().graph().links)
                linked |= fromOutput ? (l.from == pin && l.to.node == created) : (l.to == pin && l.from.node == created);
            if (!linked) fail("the new node was not linked to " + std::to_string(pin.node) + "." + pin.pin);
        });
    } else if (a == "detach") {
        const PinRef input = pinOf(j["input"]);
        moveTo(pinPos(input, true), "input " + pinName(input));
        mouseButton(0, true);
        if (j.contains("at")) dragTo(canvasPos(pointOf(j["at"])), "canvas point", 3);
        else
            dragTo([input](ScriptHost& h) -> std::optional<ImVec2> {
                auto p = h.canvas().pinScreen(input, true);
                if (p) p->x -= 60;
                return p;
            }, "a point left of the input", 3);
        mouseButton(0, false);
        idle();
        steps_.push_back([this, input](ScriptHost& h) {
            for (const Link& l : h.document().graph().links)
                if (l.to == input) return fail("the link into " + std::to_string(input.node) + "." + input.pin + " is still there");
        });
    } else if (a == "move" || a == "click") {
        const NodeId node = j["node"].get<int>();
        const auto title = [node](ScriptHost& h) { return h.canvas().nodeTitleScreen(node); };
        moveTo(title, "node " + std::to_string(node));
        const bool shift = j.value("shift", false);
        if (shift) steps_.push_back([](ScriptHost& h) { h.input().shift = true; });
        mouseButton(0, true);
        if (a == "move") {
            const CanvasPoint by = pointOf(j["by"]);
            auto target = std::make_shared<CanvasPoint>();
            steps_.push_back([node, by, target](ScriptHost& h) {
                const CanvasPoint p = h.canvas().nodePosition(node);
                *target = {p[0] + by[0], p[1] + by[1]};
            });
            for (int i = 1; i <= 4; ++i)
                steps_.push_back([by](ScriptHost& h) {
                    SyntheticInput& in = h.input();
                    in.mouse.x += static_cast<float>(by[0] * h.canvas().zoom() / 4);
                    in.mouse.y += static_cast<float>(by[1] * h.canvas().zoom() / 4);
                });
            mouseButton(0, false);
            idle();
            steps_.push_back([this, node, target](ScriptHost& h) {
                const CanvasPoint p = h.canvas().nodePosition(node);
                if (std::abs(p[0] - (*target)[0]) > 1.0 || std::abs(p[1] - (*target)[1]) > 1.0)
                    fail("node " + std::to_string(node) + " did not move to the expected position");
            });
        } else {
            mouseButton(0, false);
            if (shift) steps_.push_back([](ScriptHost& h) { h.input().shift = false; });
            idle();
        }
    } else if (a == "box_select") {
        moveTo(canvasPos(pointOf(j["from"])), "canvas point");
        mouseButton(0, true);
        dragTo(canvasPos(pointOf(j["to"])), "canvas point", 3);
        mouseButton(0, false);
        idle();
    } else if (a == "select") {
        std::set<NodeId> ids;
        for (const json& e : j["nodes"]) ids.insert(e.get<int>());
        steps_.push_back([ids](ScriptHost& h) { h.canvas().setSelection(ids); });
    } else if (a == "set_param" || a == "begin_drag" || a == "drag") {
        if (a != "drag") {
            dragNode_ = j["node"].get<int>();
            dragParam_ = j["param"].get<std::string>();
        } else if (dragNode_ < 0) {
            return fail("drag without begin_drag");
        }
        if (a == "begin_drag") return idle();
        const NodeId node = dragNode_;
        const std::string param = dragParam_;
        const json value = j["value"];
        const bool once = a == "set_param";
        if (once) dragNode_ = -1;
        steps_.push_back([this, node, param, value, once](ScriptHost& h) {
            const Node* n = h.document().graph().findNode(node);
            const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
            const int pi = def ? def->paramIndex(param) : -1;
            if (pi < 0) return fail(n ? "node " + std::to_string(node) + " has no parameter '" + param + "'" : "no node " + std::to_string(node));
            const auto v = paramFromJson(def->params[static_cast<std::size_t>(pi)], value);
            if (!v) return fail("value does not fit parameter '" + param + "'");
            std::string error;
            if (!h.inspector().editParam(node, param, *v, error)) return fail(error);
            if (once) h.inspector().endEdit();
        });
    } else if (a == "end_drag") {
        dragNode_ = -1;
        steps_.push_back([](ScriptHost& h) { h.inspector().endEdit(); });
    } else if (a == "set_setting") {
        const std::string name = j["setting"].get<std::string>();
        const json value = j["value"];
        steps_.push_back([this, name, value](ScriptHost& h) {
            MaterialSettings s = h.document().graph().settings;
            std::string error;
            if (!applySetting(s, name, value, error)) return fail(error);
            if (!h.inspector().editSettings(s, std::string(findSetting(name)->key), error)) return fail(error);
            h.inspector().endEdit();
        });
    } else if (a == "key") {
        ensureMouseOnCanvas();
        keys(j["keys"].get<std::string>());
    } else if (a == "menu") {
        clickMenu(j["path"].get<std::vector<std::string>>());
    } else if (a == "paste" && j.contains("at")) {
        moveTo(canvasPos(pointOf(j["at"])), "canvas point");
        keys("ctrl+v");
    } else if (a == "undo" || a == "redo" || a == "copy" || a == "cut" || a == "paste" || a == "duplicate" || a == "delete" ||
               a == "select_all" || a == "frame_all" || a == "frame_selection") {
        static const std::map<std::string, std::string> shortcut{
            {"undo", "ctrl+z"},     {"redo", "ctrl+shift+z"},   {"copy", "ctrl+c"},      {"cut", "ctrl+x"},
            {"paste", "ctrl+v"},    {"duplicate", "ctrl+d"},    {"delete", "delete"},    {"select_all", "ctrl+a"},
            {"frame_all", "home"},  {"frame_selection", "f"}};
        ensureMouseOnCanvas();
        keys(shortcut.at(a));
    } else if (a == "save") {
        const std::string path = j.value("path", std::string());
        steps_.push_back([this, path](ScriptHost& h) {
            std::string error;
            const std::string target = path.empty() ? h.document().path() : path;
            if (target.empty()) return fail("the preset has no file; give \"path\"");
            if (!h.save(target, error)) fail(error);
        });
    } else if (a == "screenshot") {
        const std::string path = j["path"].get<std::string>();
        steps_.push_back([path](ScriptHost& h) { h.requestScreenshot(path); });
        idle();
    } else if (a == "new" || a == "open" || a == "open_recent" || a == "drop" || a == "confirm" || a == "recover" ||
               a == "close" || a == "export_glsl" || a == "export_maps" || a == "wait_preview" || a == "save_preview" || a == "simulate_context_loss" ||
               a == "preview" || a == "thumbnails" || a == "wait_thumbnails" || a == "preset_browser") {
        hostStep(a, j, 0, false);
        idle();
    } else if (a == "expect") {
        steps_.push_back([this, j](ScriptHost& h) {
            if (const std::string m = h.hostExpect(j); !m.empty()) return fail(m);
            const Graph& g = h.document().graph();
            auto mismatch = [&](const std::string& what, const std::string& want, const std::string& got) {
                fail("expected " + what + " " + want + ", got " + got);
            };
            if (j.contains("nodes") && g.nodes.size() != j["nodes"].get<std::size_t>())
                return mismatch("nodes", j["nodes"].dump(), std::to_string(g.nodes.size()));
            if (j.contains("links") && g.links.size() != j["links"].get<std::size_t>())
                return mismatch("links", j["links"].dump(), std::to_string(g.links.size()));
            if (j.contains("selected")) {
                std::set<NodeId> want;
                for (const json& e : j["selected"]) want.insert(e.get<int>());
                if (want != h.canvas().selection()) {
                    std::string got;
                    for (NodeId id : h.canvas().selection()) got += (got.empty() ? "" : ",") + std::to_string(id);
                    return mismatch("selection", j["selected"].dump(), "[" + got + "]");
                }
            }
            const CommandStack& s = h.document().stack();
            if (j.contains("can_undo") && s.canUndo() != j["can_undo"].get<bool>()) return mismatch("can_undo", j["can_undo"].dump(), s.canUndo() ? "true" : "false");
            if (j.contains("can_redo") && s.canRedo() != j["can_redo"].get<bool>()) return mismatch("can_redo", j["can_redo"].dump(), s.canRedo() ? "true" : "false");
            if (j.contains("history") && s.size() != j["history"].get<std::size_t>())
                return mismatch("history size", j["history"].dump(), std::to_string(s.size()));
            if (j.contains("dirty") && h.document().dirty() != j["dirty"].get<bool>())
                return mismatch("dirty", j["dirty"].dump(), h.document().dirty() ? "true" : "false");
            for (const char* key : {"link", "no_link"}) {
                if (!j.contains(key)) continue;
                const json& l = j[key];
                if (!l.is_array() || l.size() != 2 || !isPin(l[0]) || !isPin(l[1])) return fail(std::string(key) + ": expected [[id, pin], [id, pin]]");
                const Link want{pinOf(l[0]), pinOf(l[1])};
                bool found = false;
                for (const Link& x : g.links) found |= x == want;
                if (found != (std::string(key) == "link")) return fail(std::string(key) + " " + l.dump() + " does not hold");
            }
            if (j.contains("param")) {
                const json& p = j["param"];
                if (!p.is_array() || p.size() != 3 || !p[0].is_number_integer() || !p[1].is_string())
                    return fail("param: expected [node id, \"name\", value]");
                const Node* n = g.findNode(p[0].get<int>());
                const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
                const int pi = def ? def->paramIndex(p[1].get<std::string>()) : -1;
                if (pi < 0) return fail("param: no such node parameter");
                const auto want = paramFromJson(def->params[static_cast<std::size_t>(pi)], p[2]);
                if (!want || !(g.param(*n, p[1].get<std::string>()) == *want)) return fail("param " + p.dump() + " does not hold");
            }
        });
    }
}

}  // namespace relevo::editor
