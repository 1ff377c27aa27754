// The material settings (a preset's "settings" object) as one table: each row's JSON key, the
// script's name for it, its type, range, default, UI label and undo merge key. The preset reader and
// writer, the SetSettings edit, the inspector and preview panels, the script's set_setting and the
// settings table of docs/PRESETS.md are all driven by it, and the loader and the edit share one
// check of the rules between settings, so an edit can never make a file the loader refuses.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/graph.h"
#include "core/result.h"

namespace relevo {

enum class SettingType {
    Number,     // a finite number in [min, max]
    Integer,    // an integer in [min, max]
    Bool,       // true or false
    Choice,     // one of `choices` by name
    Patches,    // [U, V], each an integer in [min, max]; {0, 0} in memory: absent (the surface's default grid)
    Direction,  // [x, y, z], each a number in [min, max]; not (0, 0, 0)
};

struct SettingChoice {
    std::string_view name;   // in the file and the script
    std::string_view label;  // in the UI
    int value;               // the enum's value (SurfaceKind, TessMode)
};

// A setting's value as up to three numbers: a bool is 0 or 1, a choice its enum's value.
using SettingValue = std::array<double, 3>;

struct SettingDef {
    std::string_view key;         // JSON key in "settings"
    std::string_view scriptName;  // the script's set_setting name
    SettingType type;
    int components;               // 1; 2 for Patches; 3 for Direction
    double min, max;              // per component (limits.h); unused for Bool and Choice
    std::string_view label;       // UI text, and "Set <label>" in Edit → History
    std::string_view mergeKey;    // consecutive edits of the same key coalesce into one undo step during a drag
    std::vector<SettingChoice> choices;  // Choice only, in the order messages, docs and combos list them
    std::string_view meaning;     // one line for docs/PRESETS.md
    SettingValue (*get)(const MaterialSettings&);
    void (*set)(MaterialSettings&, const SettingValue&);  // integers saturate; clamp with conformSettings

    SettingValue defaultValue() const { return get(MaterialSettings{}); }
    bool integral() const { return type == SettingType::Integer || type == SettingType::Patches; }
    const SettingChoice* choice(std::string_view name) const;
    const SettingChoice* choiceOf(int value) const;
    // `expected "a" or "b"` / `expected one of "a", "b", "c"`: the loader's wording.
    std::string expectedChoices() const;
};

// Every setting, in the canonical order the writer uses.
const std::vector<SettingDef>& settingDefs();
// By JSON key or script name; null when there is none.
const SettingDef* findSetting(std::string_view keyOrScriptName);
// By JSON key, for code that names a setting it knows exists (throws std::out_of_range otherwise).
const SettingDef& settingDef(std::string_view key);

// [SECTION] Rules between settings, shared by the loader and the edit command
struct SettingProblem {
    std::string key;  // the setting the message is located at, e.g. "pomMinSamples"
    std::string message;
};
// pomMinSamples ≤ pomMaxSamples; lightDirection not (0, 0, 0).
std::vector<SettingProblem> settingsConflicts(const MaterialSettings& settings);

// What an edit may set, exactly the loader's limits: each value outside its range is clamped into it
// (a widget's edit, a script's number); a value that no clamp makes valid — NaN or infinity, an unknown
// choice, patches with one side 0 or below 1 (ParamRange) — and any conflict between settings
// (ParamRule) is refused, naming why, and `settings` may then be partly clamped (callers work on a copy).
Status conformSettings(MaterialSettings& settings);

// [SECTION] Values given as JSON (the script's set_setting): a number, an integer, true/false, a
// choice's name, [U, V] or [x, y, z]. The type must fit (else Schema); the range is conformSettings's job.
Result<SettingValue> settingValueFromJson(const SettingDef& def, const nlohmann::json& value);

// [SECTION] Docs: the settings table of docs/PRESETS.md (between its "settings table" markers).
std::string settingsMarkdown();

}  // namespace relevo
