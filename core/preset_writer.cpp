// Canonical preset writing: the same bytes for the same preset, atomic replace.
#include <nlohmann/json.hpp>

#include "core/node_def.h"
#include "core/preset.h"
#include "core/settings_table.h"

namespace relevo {
namespace {

using ordered = nlohmann::ordered_json;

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
        if (n.muted) node["muted"] = true;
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
    if (!preset.graph.settings.mesh.empty()) settings["mesh"] = preset.graph.settings.mesh;
    root["settings"] = settings;
    ordered editor;
    ordered positions = ordered::object();
    // Appended to the object's vector as they come: the ids are unique and in order already, and
    // ordered_json's operator[] would search every key so far (quadratic in the nodes).
    auto& entries = static_cast<ordered::object_t::Container&>(positions.get_ref<ordered::object_t&>());
    for (const auto& [id, pos] : preset.editor.nodePositions) entries.emplace_back(std::to_string(id), ordered::array({pos[0], pos[1]}));
    editor["nodes"] = positions;
    ordered collapsed = ordered::array();
    for (NodeId id : preset.editor.collapsed)
        if (preset.graph.findNode(id)) collapsed.push_back(id);  // a removed node's entry (kept for undo) is not saved
    if (!collapsed.empty()) editor["collapsed"] = collapsed;
    ordered frames = ordered::array();
    for (const CanvasFrame& f : preset.editor.frames)
        frames.push_back({{"title", f.title}, {"color", {f.color[0], f.color[1], f.color[2]}}, {"rect", {f.rect[0], f.rect[1], f.rect[2], f.rect[3]}}});
    if (!frames.empty()) editor["frames"] = frames;
    ordered groups = ordered::array();
    for (const NodeGroup& g : preset.editor.groups) {
        ordered members = ordered::array();
        for (NodeId id : g.nodes)
            if (preset.graph.findNode(id)) members.push_back(id);
        if (members.empty()) continue;
        ordered group;
        group["name"] = g.name;
        group["nodes"] = members;
        for (int side = 0; side < 2; ++side) {
            ordered pins = ordered::array();
            for (const PinRef& pin : side == 0 ? g.inputs : g.outputs)
                if (g.nodes.count(pin.node) && preset.graph.findNode(pin.node)) pins.push_back(pinRef(pin));
            group[side == 0 ? "inputs" : "outputs"] = pins;
        }
        groups.push_back(group);
    }
    if (!groups.empty()) editor["groups"] = groups;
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
