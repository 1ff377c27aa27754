// The material settings table, the rules between settings and the edit's clamp.
#include "core/settings_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/limits.h"
#include "core/mesh.h"

namespace relevo {
namespace {

// Saturating, so a script's 1e12 cannot overflow an int before conformSettings clamps it.
int toInt(double x) {
    if (std::isnan(x)) return 0;
    return static_cast<int>(std::clamp(x, -1e9, 1e9));
}

std::vector<SettingDef> makeTable() {
    using T = SettingType;
    using S = MaterialSettings;
    using V = SettingValue;
    const double light = limits::kLightDirection;
    return {
        {"heightScale", "height_scale", T::Number, 1, 0.0, limits::kHeightScale, "height scale", "heightScale", {},
         "H in P = S + H·h·N: how far the surface moves along its normal per unit of h",
         [](const S& s) { return V{s.heightScale, 0, 0}; }, [](S& s, const V& v) { s.heightScale = v[0]; }},
        {"surface", "surface", T::Choice, 1, 0, 0, "surface", "surface",
         {{"sphere", "sphere", int(SurfaceKind::Sphere)},
          {"cylinder", "cylinder", int(SurfaceKind::Cylinder)},
          {"torus", "torus", int(SurfaceKind::Torus)},
          {"plane", "plane", int(SurfaceKind::Plane)}},
         "the base surface S the preview and every render displace",
         [](const S& s) { return V{double(s.surface), 0, 0}; },
         [](S& s, const V& v) { s.surface = static_cast<SurfaceKind>(toInt(v[0])); }},
        {"tessInner", "tess_inner", T::Integer, 1, 1, limits::kTessLevel, "tess inner", "tessInner", {},
         "uniform mode: the inner tessellation level of every patch",
         [](const S& s) { return V{double(s.tessInner), 0, 0}; }, [](S& s, const V& v) { s.tessInner = toInt(v[0]); }},
        {"tessOuter", "tess_outer", T::Integer, 1, 1, limits::kTessLevel, "tess outer", "tessOuter", {},
         "uniform mode: the outer tessellation level of every patch edge",
         [](const S& s) { return V{double(s.tessOuter), 0, 0}; }, [](S& s, const V& v) { s.tessOuter = toInt(v[0]); }},
        {"tessellation", "tessellation", T::Choice, 1, 0, 0, "tessellation", "tessellation",
         {{"adaptive", "adaptive", int(TessMode::Adaptive)}, {"uniform", "uniform (thesis)", int(TessMode::Uniform)}},
         "`adaptive`: levels from each edge's size on screen, with patch culling; `uniform`: the thesis's fixed levels",
         [](const S& s) { return V{double(s.tessellation), 0, 0}; },
         [](S& s, const V& v) { s.tessellation = static_cast<TessMode>(toInt(v[0])); }},
        {"patches", "patches", T::Patches, 2, 1, limits::kPatchesPerSide, "patches", "patches", {},
         "U × V patches per surface; absent: the surface's default grid",
         [](const S& s) { return V{double(s.patches[0]), double(s.patches[1]), 0}; },
         [](S& s, const V& v) { s.patches = {toInt(v[0]), toInt(v[1])}; }},
        {"pixelsPerEdge", "pixels_per_edge", T::Number, 1, limits::kMinPixelsPerEdge, limits::kMaxPixelsPerEdge,
         "pixels per edge", "pixelsPerEdge", {}, "adaptive mode: the target triangle edge on screen, in pixels",
         [](const S& s) { return V{s.pixelsPerEdge, 0, 0}; }, [](S& s, const V& v) { s.pixelsPerEdge = v[0]; }},
        {"pomMinSamples", "pom_min_samples", T::Integer, 1, 1, limits::kPomSamples, "POM min samples", "pomMinSamples", {},
         "POM's ray-march samples at normal incidence (at most pomMaxSamples)",
         [](const S& s) { return V{double(s.pomMinSamples), 0, 0}; }, [](S& s, const V& v) { s.pomMinSamples = toInt(v[0]); }},
        {"pomMaxSamples", "pom_max_samples", T::Integer, 1, 1, limits::kPomSamples, "POM max samples", "pomMaxSamples", {},
         "POM's ray-march samples at grazing angles",
         [](const S& s) { return V{double(s.pomMaxSamples), 0, 0}; }, [](S& s, const V& v) { s.pomMaxSamples = toInt(v[0]); }},
        {"pomSoftShadows", "pom_soft_shadows", T::Bool, 1, 0, 1, "POM soft shadows", "pomSoftShadows", {},
         "POM's soft self-shadowing towards the light",
         [](const S& s) { return V{s.pomSoftShadows ? 1.0 : 0.0, 0, 0}; }, [](S& s, const V& v) { s.pomSoftShadows = v[0] != 0; }},
        {"lightDirection", "light_direction", T::Direction, 3, -light, light, "light direction", "lightDirection", {},
         "towards the light, world space (normalised when drawn); not (0, 0, 0)",
         [](const S& s) { return V{s.lightDirection[0], s.lightDirection[1], s.lightDirection[2]}; },
         [](S& s, const V& v) { s.lightDirection = {v[0], v[1], v[2]}; }},
    };
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

std::string typeName(const SettingDef& d) {
    switch (d.type) {
        case SettingType::Number: return "number";
        case SettingType::Integer: return "integer";
        case SettingType::Bool: return "boolean";
        case SettingType::Choice: return "string";
        case SettingType::Patches: return "[U, V] integers";
        case SettingType::Direction: return "[x, y, z] numbers";
    }
    return "";
}

}  // namespace

const SettingChoice* SettingDef::choice(std::string_view name) const {
    for (const SettingChoice& c : choices)
        if (c.name == name) return &c;
    return nullptr;
}

const SettingChoice* SettingDef::choiceOf(int value) const {
    for (const SettingChoice& c : choices)
        if (c.value == value) return &c;
    return nullptr;
}

std::string SettingDef::expectedChoices() const {
    std::string out = choices.size() == 2 ? "expected " : "expected one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i > 0) out += choices.size() == 2 ? " or " : ", ";
        out += '"';
        out.append(choices[i].name);
        out += '"';
    }
    return out;
}

const std::vector<SettingDef>& settingDefs() {
    static const std::vector<SettingDef> table = makeTable();
    return table;
}

const SettingDef* findSetting(std::string_view name) {
    for (const SettingDef& d : settingDefs())
        if (d.key == name || d.scriptName == name) return &d;
    return nullptr;
}

const SettingDef& settingDef(std::string_view key) {
    for (const SettingDef& d : settingDefs())
        if (d.key == key) return d;
    throw std::out_of_range("no setting '" + std::string(key) + "'");
}

std::vector<SettingProblem> settingsConflicts(const MaterialSettings& s) {
    std::vector<SettingProblem> out;
    if (s.pomMinSamples > s.pomMaxSamples)
        out.push_back({"pomMinSamples", "pomMinSamples (" + std::to_string(s.pomMinSamples) + ") is above pomMaxSamples (" +
                                            std::to_string(s.pomMaxSamples) + ")"});
    if (s.lightDirection[0] == 0 && s.lightDirection[1] == 0 && s.lightDirection[2] == 0)
        out.push_back({"lightDirection", "the light direction must not be (0, 0, 0)"});
    return out;
}

Status conformSettings(MaterialSettings& s) {
    const auto refused = [](std::string message) { return Diagnostic::error(ErrorCode::ParamRange, std::move(message)); };
    for (const SettingDef& d : settingDefs()) {
        SettingValue v = d.get(s);
        const std::string name(d.key);
        switch (d.type) {
            case SettingType::Bool: continue;
            case SettingType::Choice:
                if (!d.choiceOf(toInt(v[0]))) return refused(name + ": not one of its choices");
                continue;
            case SettingType::Patches:
                if (v[0] == 0 && v[1] == 0) continue;  // the surface's default grid
                if (v[0] < d.min || v[1] < d.min)
                    return refused(name + ": each side must be " + number(d.min) + ".." + number(d.max) +
                                   " (or both 0 for the surface's default grid)");
                break;
            case SettingType::Number:
            case SettingType::Integer:
            case SettingType::Direction: break;
        }
        for (int c = 0; c < d.components; ++c) {
            double& x = v[static_cast<std::size_t>(c)];
            if (!std::isfinite(x)) return refused(name + ": expected a finite number");
            x = std::clamp(x, d.min, d.max);
        }
        d.set(s, v);
    }
    if (!s.mesh.empty() && !isMeshSettingValue(s.mesh)) return refused("mesh: expected the path of a .obj, .gltf or .glb file");
    if (const auto problems = settingsConflicts(s); !problems.empty()) return Diagnostic::error(ErrorCode::ParamRule, problems.front().message);
    return {};
}

Result<SettingValue> settingValueFromJson(const SettingDef& d, const nlohmann::json& j) {
    // Schema: a value of another JSON type; ParamRange: a name that is not one of the choices.
    const auto bad = [&](const std::string& what, ErrorCode code = ErrorCode::Schema) {
        return Diagnostic::error(code, "setting '" + std::string(d.scriptName) + "' takes " + what + ", got " + j.dump());
    };
    SettingValue v{0, 0, 0};
    switch (d.type) {
        case SettingType::Number:
            if (!j.is_number()) return bad("a number");
            v[0] = j.get<double>();
            return v;
        case SettingType::Integer:
            if (!j.is_number_integer() && !j.is_number_unsigned()) return bad("an integer");
            v[0] = j.get<double>();
            return v;
        case SettingType::Bool:
            if (!j.is_boolean()) return bad("true or false");
            v[0] = j.get<bool>() ? 1 : 0;
            return v;
        case SettingType::Choice: {
            const SettingChoice* c = j.is_string() ? d.choice(j.get<std::string>()) : nullptr;
            if (!c) return bad(d.expectedChoices().substr(9), j.is_string() ? ErrorCode::ParamRange : ErrorCode::Schema);  // drop "expected "
            v[0] = c->value;
            return v;
        }
        case SettingType::Patches:
        case SettingType::Direction: {
            const bool integers = d.type == SettingType::Patches;
            const std::string what = integers ? "[U, V] integers" : "[x, y, z] numbers";
            if (!j.is_array() || j.size() != static_cast<std::size_t>(d.components)) return bad(what);
            for (int c = 0; c < d.components; ++c) {
                const nlohmann::json& e = j[static_cast<std::size_t>(c)];
                if (integers ? !(e.is_number_integer() || e.is_number_unsigned()) : !e.is_number()) return bad(what);
                v[static_cast<std::size_t>(c)] = e.get<double>();
            }
            return v;
        }
    }
    return bad("a value");
}

std::string settingsMarkdown() {
    std::string out =
        "| key | type | range | default | editor label | script `set_setting` | meaning |\n"
        "|---|---|---|---|---|---|---|\n";
    for (const SettingDef& d : settingDefs()) {
        const SettingValue def = d.defaultValue();
        std::string range, value;
        switch (d.type) {
            case SettingType::Number:
                range = "[" + number(d.min) + ", " + number(d.max) + "]";
                value = nlohmann::json(def[0]).dump();
                break;
            case SettingType::Integer:
                range = number(d.min) + ".." + number(d.max);
                value = number(def[0]);
                break;
            case SettingType::Bool:
                range = "`true`, `false`";
                value = def[0] != 0 ? "`true`" : "`false`";
                break;
            case SettingType::Choice:
                for (const SettingChoice& c : d.choices) range += (range.empty() ? "" : ", ") + ("`\"" + std::string(c.name) + "\"`");
                value = "`\"" + std::string(d.choiceOf(toInt(def[0]))->name) + "\"`";
                break;
            case SettingType::Patches:
                range = "each " + number(d.min) + ".." + number(d.max);
                value = def[0] == 0 && def[1] == 0 ? "absent" : "[" + number(def[0]) + ", " + number(def[1]) + "]";
                break;
            case SettingType::Direction:
                range = "each [" + number(d.min) + ", " + number(d.max) + "]";
                value = "[" + nlohmann::json(def[0]).dump() + ", " + nlohmann::json(def[1]).dump() + ", " +
                        nlohmann::json(def[2]).dump() + "]";
                break;
        }
        out += "| `" + std::string(d.key) + "` | " + typeName(d) + " | " + range + " | " + value + " | " + std::string(d.label) +
               " | `" + std::string(d.scriptName) + "` | " + std::string(d.meaning) + " |\n";
    }
    out += "\nBetween settings: `pomMinSamples` ≤ `pomMaxSamples`, and `lightDirection` is not (0, 0, 0).\n";
    return out;
}

}  // namespace relevo
