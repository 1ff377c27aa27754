// Script actions that edit through the inspector (parameters, slider drags, settings) and save.
#include "app/editor/inspector_panel.h"
#include "app/editor/script/script_actions.h"
#include "app/editor/script/script_values.h"
#include "app/editor/work_session.h"
#include "core/settings_table.h"

namespace relevo::editor {
namespace {

using json = nlohmann::json;
using Steps = ScriptSteps;

// The inspector's edit of one setting (core/settings_table.h, by its script name or JSON key): the
// value's type must fit; out of its range it is clamped by the edit as a widget's would be.
Status applySetting(MaterialSettings& s, const std::string& name, const json& j) {
    const SettingDef* d = findSetting(name);
    if (!d) return Diagnostic::error(ErrorCode::UnknownParam, "no setting '" + name + "'");
    const Result<SettingValue> v = settingValueFromJson(*d, j);
    if (!v) return v.error();
    d->set(s, *v);
    return {};
}

std::string setSettingHelp() {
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
}

// set_param, and each drag of begin_drag … end_drag: one inspector edit (a drag's merge into one step).
// refused: the edit must be refused with a message containing it (empty: it must succeed).
void editParam(Steps& s, const json& value, bool once, const std::string& refused = {}) {
    const NodeId node = s.dragNode;
    const std::string param = s.dragParam;
    if (once) s.dragNode = -1;
    s.then([&s, node, param, value, once, refused](ScriptHost& h) {
        const Node* n = h.document().graph().findNode(node);
        const NodeDef* def = n ? findNodeDef(n->type) : nullptr;
        const int pi = def ? def->paramIndex(param) : -1;
        if (pi < 0) return s.fail(n ? "node " + std::to_string(node) + " has no parameter '" + param + "'" : "no node " + std::to_string(node));
        const auto v = paramFromJson(def->params[static_cast<std::size_t>(pi)], value);
        if (!v) return s.fail("value does not fit parameter '" + param + "'");
        Status done = h.inspector().editParam(node, param, *v);
        if (once) h.inspector().endEdit();
        if (!refused.empty()) {
            if (done) return s.fail("expected the edit to be refused (\"" + refused + "\"), but it was made");
            if (done.error().message.find(refused) == std::string::npos) return s.fail("refused with \"" + done.error().message + "\"");
            return;
        }
        if (!done) return s.fail(done.error().message);
    });
}

}  // namespace

std::vector<ScriptActionDef> editActions() {
    return {
        {"set_param", {{"node", Field::Int, true}, {"param", Field::String, true}, {"value", Field::Any, true}, {"refused", Field::String, false}},
         "the inspector's edit of one parameter (number, [x, y(, z)], enum name or index, string); refused: it must be refused with "
         "a message containing this",
         [](Steps& s, const json& j) {
             s.dragNode = j["node"].get<int>();
             s.dragParam = j["param"].get<std::string>();
             editParam(s, j["value"], true, j.value("refused", std::string()));
         }},
        {"begin_drag", {{"node", Field::Int, true}, {"param", Field::String, true}}, "start dragging a parameter's slider",
         [](Steps& s, const json& j) {
             s.dragNode = j["node"].get<int>();
             s.dragParam = j["param"].get<std::string>();
             s.idle();
         }},
        {"drag", {{"value", Field::Any, true}}, "the dragged slider's value now",
         [](Steps& s, const json& j) {
             if (s.dragNode < 0) return s.fail("drag without begin_drag");
             editParam(s, j["value"], false);
         }},
        {"end_drag", {}, "release the slider: the drag is one undo step",
         [](Steps& s, const json&) {
             s.dragNode = -1;
             s.then([](ScriptHost& h) { h.inspector().endEdit(); });
         }},
        {"set_setting", {{"setting", Field::String, true}, {"value", Field::Any, true}}, setSettingHelp(),
         [](Steps& s, const json& j) {
             const std::string name = j["setting"].get<std::string>();
             const json value = j["value"];
             s.then([&s, name, value](ScriptHost& h) {
                 MaterialSettings settings = h.document().graph().settings;
                 if (Status applied = applySetting(settings, name, value); !applied) return s.fail(applied.error().message);
                 if (Status done = h.inspector().editSettings(settings, std::string(findSetting(name)->key)); !done)
                     return s.fail(done.error().message);
                 h.inspector().endEdit();
             });
         }},
        {"save", {{"path", Field::String, false}}, "save the preset (to path, or to its file)",
         [](Steps& s, const json& j) {
             const std::string path = j.value("path", std::string());
             s.then([&s, path](ScriptHost& h) {
                 const std::string target = path.empty() ? h.document().path() : path;
                 if (target.empty()) return s.fail("the preset has no file; give \"path\"");
                 if (Status saved = h.session().save(target); !saved) s.fail(locatedMessage(saved.error()));
             });
         }},
    };
}

}  // namespace relevo::editor
