// The inspector panel: one widget per parameter, chosen by the parameter's type and range.
#include "app/editor/inspector_panel.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <type_traits>
#include <vector>

#include "app/editor/param_widgets.h"
#include "app/image/oiio_image_loader.h"
#include "core/limits.h"
#include "core/node_def.h"
#include "core/settings_table.h"

namespace relevo::editor {
namespace {
constexpr float kLabelWidth = 0.4f;

bool isImageFile(const std::filesystem::path& p) { return isReadableImagePath(p.string()); }
}  // namespace

bool InspectorPanel::isLinked(NodeId node, const std::string& input) const {
    return std::any_of(doc_.graph().links.begin(), doc_.graph().links.end(),
                       [&](const Link& l) { return l.to == PinRef{node, input}; });
}

Status InspectorPanel::editParam(NodeId node, const std::string& param, ParamValue value) {
    return doc_.execute(makeSetParam(node, param, std::move(value)));
}

Status InspectorPanel::editSettings(const MaterialSettings& settings, const std::string& what) {
    return doc_.execute(makeSetSettings(settings, what));
}

void InspectorPanel::after(bool edited, bool released) {
    (void)edited;
    if (released) endEdit();
}

void InspectorPanel::draw(const std::set<NodeId>& selection) {
    if (selection.size() == 1) {
        if (const Node* n = doc_.graph().findNode(*selection.begin())) drawNode(*n);
    } else if (selection.empty()) {
        ImGui::TextDisabled("Select a node to edit its parameters.");
    } else {
        ImGui::TextDisabled("%zu nodes selected.", selection.size());
    }
    ImGui::Spacing();
    drawExposedParameters();
    drawSettings();
}

std::vector<ExposedParameter> exposedParameters(const Graph& graph) {
    std::vector<ExposedParameter> list;
    for (const Node& n : graph.nodes)
        if (n.type == "parameter")
            list.push_back({n.id, graph.param(n, "name").text, graph.param(n, "value").number[0], graph.param(n, "min").number[0],
                            graph.param(n, "max").number[0]});
    return list;
}

// Every exposed parameter as a slider over its own range, the material's controls for its users.
void InspectorPanel::drawExposedParameters() {
    const std::vector<ExposedParameter> list = exposedParameters(doc_.graph());
    if (list.empty() || !ImGui::CollapsingHeader("Exposed parameters", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * (1 - kLabelWidth));
    for (const ExposedParameter& e : list) {
        ImGui::PushID(e.node);
        double v = e.value;
        const double lo = std::min(e.min, e.max), hi = std::max(e.min, e.max);
        const bool changed = ImGui::SliderScalar(e.name.c_str(), ImGuiDataType_Double, &v, &lo, &hi, "%.4g", ImGuiSliderFlags_AlwaysClamp);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Exposed parameter #%d, in [%g, %g]", e.node, e.min, e.max);
        if (changed)
            if (Status done = editParam(e.node, "value", ParamValue::makeFloat(v)); !done) log_.error(done.error().message);
        if (ImGui::IsItemDeactivated()) endEdit();
        ImGui::PopID();
    }
    ImGui::PopItemWidth();
}

void InspectorPanel::drawNode(const Node& node) {
    const NodeDef* def = findNodeDef(node.type);
    if (!def) {
        ImGui::TextColored({1, 0.4f, 0.3f, 1}, "unknown node type '%s'", node.type.c_str());
        return;
    }
    ImGui::Text("%s  #%d", def->title.c_str(), node.id);
    ImGui::PushTextWrapPos(0.0f);  // wrapped at the panel's edge, never cut
    ImGui::TextDisabled("%s", def->description.c_str());
    ImGui::PopTextWrapPos();
    ImGui::Separator();
    ramps_.draw(node);
    if (def->params.empty()) ImGui::TextDisabled("No parameters.");
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * (1 - kLabelWidth));
    for (const ParamDef& pd : def->params) {
        ImGui::PushID(pd.name.c_str());
        ParamValue v = doc_.graph().param(node, pd.name);
        bool changed = false;
        if ((pd.inputValue && isLinked(node.id, pd.name)) || !paramInUse(doc_.graph(), node, *def, pd)) {  // not read
            ImGui::PopID();
            continue;
        }
        switch (pd.type) {
            case ParamType::Float:
            case ParamType::Int:
            case ParamType::Vec2:
            case ParamType::Vec3:
            case ParamType::Color:
            case ParamType::Enum: {
                // An exposed parameter's value: the slider spans the node's own [min, max], not the type's.
                ParamDef ranged = pd;
                if (node.type == "parameter" && pd.name == "value") {
                    ranged.min = std::min(doc_.graph().param(node, "min").number[0], doc_.graph().param(node, "max").number[0]);
                    ranged.max = std::max(doc_.graph().param(node, "min").number[0], doc_.graph().param(node, "max").number[0]);
                }
                changed = numericParamWidget(pd.name.c_str(), ranged, v);
                break;
            }
            case ParamType::String: {
                char buf[limits::kStringBytes + 1];
                const std::size_t n = std::min(v.text.size(), limits::kStringBytes);
                v.text.copy(buf, n);
                buf[n] = '\0';
                if (def->readsImage && pd.name == "path") {
                    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * (1 - kLabelWidth) - 30);
                    changed = ImGui::InputText("##path", buf, static_cast<std::size_t>(pd.max) + 1, ImGuiInputTextFlags_EnterReturnsTrue);
                    ImGui::PopItemWidth();
                    if (changed) v.text = buf;
                    ImGui::SameLine();
                    std::string picked = v.text;
                    if (filePicker(picked)) {
                        v.text = picked;
                        changed = true;
                    }
                    ImGui::SameLine();
                    ImGui::TextUnformatted(pd.name.c_str());
                } else {
                    changed = ImGui::InputText(pd.name.c_str(), buf, static_cast<std::size_t>(pd.max) + 1, ImGuiInputTextFlags_EnterReturnsTrue);
                    if (changed) v.text = buf;
                }
                break;
            }
        }
        if (ImGui::IsItemHovered() && !pd.description.empty()) ImGui::SetTooltip("%s", pd.description.c_str());
        const bool released = ImGui::IsItemDeactivated() || pd.type == ParamType::Enum || pd.type == ParamType::String;
        if (changed) {
            if (Status done = editParam(node.id, pd.name, v); !done) log_.error(done.error().message);
        }
        if (released) endEdit();
        ImGui::PopID();
    }
    ImGui::PopItemWidth();
}

bool InspectorPanel::filePicker(std::string& path) {
    bool picked = false;
    if (ImGui::Button("…")) {
        namespace fs = std::filesystem;
        const fs::path base = doc_.path().empty() ? fs::current_path() : fs::absolute(doc_.path()).parent_path();
        browseDir_ = path.empty() ? base.string() : fs::absolute(base / path).parent_path().string();
        ImGui::OpenPopup("Choose image");
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Choose an image file");
    if (ImGui::BeginPopup("Choose image")) {
        namespace fs = std::filesystem;
        ImGui::TextDisabled("%s", browseDir_.c_str());
        ImGui::BeginChild("##files", {420, 260});
        std::error_code ec;
        if (ImGui::Selectable("../")) browseDir_ = fs::path(browseDir_).parent_path().string();
        std::vector<fs::directory_entry> entries;
        for (const auto& e : fs::directory_iterator(browseDir_, ec)) entries.push_back(e);
        std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
        for (const auto& e : entries) {
            const std::string name = e.path().filename().string() + (e.is_directory() ? "/" : "");
            if (!e.is_directory() && !isImageFile(e.path())) continue;
            if (ImGui::Selectable(name.c_str())) {
                if (e.is_directory()) browseDir_ = e.path().string();
                else {
                    const fs::path base = doc_.path().empty() ? fs::current_path() : fs::absolute(doc_.path()).parent_path();
                    path = fs::relative(e.path(), base, ec).string();
                    if (ec || path.empty()) path = e.path().string();
                    picked = true;
                    ImGui::CloseCurrentPopup();
                }
            }
        }
        ImGui::EndChild();
        ImGui::EndPopup();
    }
    return picked;
}

void InspectorPanel::drawSettings() {
    if (!ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) return;
    MaterialSettings s = doc_.graph().settings;
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * (1 - kLabelWidth));
    auto commit = [&](bool changed, const char* what) {
        if (changed) {
            if (Status done = editSettings(s, what); !done) log_.error(done.error().message);
        }
        if (ImGui::IsItemDeactivated()) endEdit();
    };
    // Ranges, labels and choices from core/settings_table.h; `what` is the setting's key.
    auto number = [&](const char* key, double& value, float speed, const char* format) {
        const SettingDef& d = settingDef(key);
        const std::string label(d.label);
        commit(ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &value, speed, &d.min, &d.max, format, ImGuiSliderFlags_AlwaysClamp), key);
    };
    auto integer = [&](const char* key, int& value) {
        const SettingDef& d = settingDef(key);
        const std::string label(d.label);
        commit(ImGui::SliderInt(label.c_str(), &value, static_cast<int>(d.min), static_cast<int>(d.max), "%d", ImGuiSliderFlags_AlwaysClamp), key);
    };
    auto choice = [&](const char* key, auto& value) {
        const SettingDef& d = settingDef(key);
        const std::string label(d.label);
        std::vector<std::string> names;
        std::vector<const char*> items;
        int index = -1;
        for (const SettingChoice& c : d.choices) {
            if (c.value == static_cast<int>(value)) index = static_cast<int>(names.size());
            names.emplace_back(c.label);
        }
        for (const std::string& n : names) items.push_back(n.c_str());
        const bool changed = ImGui::Combo(label.c_str(), &index, items.data(), static_cast<int>(items.size()));
        if (changed) value = static_cast<std::remove_reference_t<decltype(value)>>(d.choices[static_cast<std::size_t>(index)].value);
        commit(changed, key);
        if (changed) endEdit();
    };
    number("heightScale", s.heightScale, 0.01f, "%.3f");
    choice("surface", s.surface);
    choice("tessellation", s.tessellation);
    if (s.tessellation == TessMode::Adaptive) {
        number("pixelsPerEdge", s.pixelsPerEdge, 0.05f, "%.2f");
    } else {
        integer("tessInner", s.tessInner);
        integer("tessOuter", s.tessOuter);
    }
    integer("pomMinSamples", s.pomMinSamples);
    integer("pomMaxSamples", s.pomMaxSamples);
    const bool shadows = ImGui::Checkbox(std::string(settingDef("pomSoftShadows").label).c_str(), &s.pomSoftShadows);
    commit(shadows, "pomSoftShadows");
    if (shadows) endEdit();
    const SettingDef& light = settingDef("lightDirection");
    commit(ImGui::DragScalarN(std::string(light.label).c_str(), ImGuiDataType_Double, s.lightDirection.data(), 3, 0.01f, &light.min,
                              &light.max, "%.2f", ImGuiSliderFlags_AlwaysClamp),
           "lightDirection");
    ImGui::PopItemWidth();
}

}  // namespace relevo::editor
