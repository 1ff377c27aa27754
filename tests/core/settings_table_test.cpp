// The settings table (core/settings_table.h) drives the loader, the writer and the edit: every row
// round-trips at both ends of its range, the edit's clamp lands inside what the loader takes, and
// docs/PRESETS.md holds the table as settingsMarkdown() writes it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/preset.h"
#include "core/settings_table.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

Preset withSettings(const MaterialSettings& s) {
    Preset p;
    p.graph.addNode("output");
    p.graph.settings = s;
    return p;
}

MaterialSettings reloaded(const MaterialSettings& s) {
    const PresetLoad load = parsePreset(serializePreset(withSettings(s)), "settings.json");
    for (const Diagnostic& d : load.diagnostics) ADD_FAILURE() << formatDiagnostic(d);
    return load.preset ? load.preset->graph.settings : MaterialSettings{};
}

TEST(SettingsTable, EveryRowRoundTripsAtBothEndsOfItsRange) {
    ASSERT_EQ(settingDefs().size(), 11u);
    for (const SettingDef& d : settingDefs()) {
        EXPECT_EQ(findSetting(d.key), &d);
        EXPECT_EQ(findSetting(d.scriptName), &d);
        std::vector<SettingValue> values;
        if (d.type == SettingType::Choice)
            for (const SettingChoice& c : d.choices) values.push_back({double(c.value), 0, 0});
        else if (d.type == SettingType::Bool)
            values = {{0, 0, 0}, {1, 0, 0}};
        else
            values = {{d.min, d.min, d.min}, {d.max, d.max, d.max}};
        for (const SettingValue& v : values) {
            MaterialSettings s;
            d.set(s, v);
            if (d.type == SettingType::Integer && d.key == "pomMaxSamples") s.pomMinSamples = 1;  // min ≤ max
            if (d.type == SettingType::Integer && d.key == "pomMinSamples") s.pomMaxSamples = int(d.max);
            EXPECT_EQ(reloaded(s), s) << d.key << " = " << v[0];
            MaterialSettings conformed = s;
            EXPECT_TRUE(test::succeeded(conformSettings(conformed))) << d.key;
            EXPECT_EQ(conformed, s) << d.key;
        }
    }
}

TEST(SettingsTable, TheEditsClampLandsInsideTheLoadersRange) {
    for (const SettingDef& d : settingDefs()) {
        if (d.type == SettingType::Bool || d.type == SettingType::Choice) continue;
        for (double past : {d.min - 1000, d.max + 1e9}) {
            MaterialSettings s;
            d.set(s, {past, past, past});
            if (d.type == SettingType::Patches && past < d.min) {
                EXPECT_TRUE(test::failedWith(conformSettings(s), ErrorCode::ParamRange)) << d.key << ": a side below 1 is refused";
                continue;
            }
            if (d.key == "pomMinSamples" && past > d.max) s.pomMaxSamples = int(d.max);
            if (d.key == "pomMaxSamples" && past < d.min) s.pomMinSamples = 1;
            ASSERT_TRUE(test::succeeded(conformSettings(s))) << d.key << " = " << past;
            const SettingValue v = d.get(s);
            for (int c = 0; c < d.components; ++c) EXPECT_EQ(v[std::size_t(c)], past < d.min ? d.min : d.max) << d.key;
            EXPECT_EQ(reloaded(s), s) << d.key;
        }
    }
    MaterialSettings nan;
    nan.heightScale = std::nan("");
    EXPECT_TRUE(test::failedWith(conformSettings(nan), ErrorCode::ParamRange));
    MaterialSettings unknown;
    unknown.surface = static_cast<SurfaceKind>(9);
    EXPECT_TRUE(test::failedWith(conformSettings(unknown), ErrorCode::ParamRange));
}

TEST(SettingsTable, TheLoaderAndTheEditShareTheRulesBetweenSettings) {
    MaterialSettings s;
    s.pomMinSamples = 60;
    s.pomMaxSamples = 50;
    s.lightDirection = {0, 0, 0};
    const auto problems = settingsConflicts(s);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].key, "pomMinSamples");
    EXPECT_EQ(problems[1].key, "lightDirection");
    MaterialSettings edited = s;
    const Status conformed = conformSettings(edited);
    ASSERT_TRUE(test::failedWith(conformed, ErrorCode::ParamRule));
    EXPECT_EQ(conformed.error().message, problems[0].message);
    const PresetLoad load = parsePreset(serializePreset(withSettings(s)), "rules.json");
    EXPECT_FALSE(load.preset);
    ASSERT_EQ(load.diagnostics.size(), 2u);
    EXPECT_EQ(load.diagnostics[0].pointer, "/settings/pomMinSamples");
    EXPECT_EQ(load.diagnostics[0].message, problems[0].message);
    EXPECT_EQ(load.diagnostics[0].code, ErrorCode::ParamRule);
    EXPECT_EQ(load.diagnostics[1].pointer, "/settings/lightDirection");
}

TEST(SettingsTable, PresetsMdHoldsTheGeneratedTable) {
    std::ifstream in(std::string(RELEVO_SOURCE_DIR) + "/docs/PRESETS.md");
    ASSERT_TRUE(in);
    std::stringstream text;
    text << in.rdbuf();
    const std::string doc = text.str();
    const std::string begin = "<!-- BEGIN settings table", end = "<!-- END settings table -->";
    const std::size_t a = doc.find(begin), b = doc.find(end);
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    const std::size_t from = doc.find('\n', a) + 1;
    EXPECT_EQ(doc.substr(from, b - from), settingsMarkdown())
        << "docs/PRESETS.md's settings table is stale: put this between its markers:\n" << settingsMarkdown();
}

}  // namespace
}  // namespace relevo
