// No sequence of edits makes a file the loader refuses (#16): 10 000 seeded random edits — settings
// with values in and out of range, adds of every node type, pastes, links legal and not, unlinks,
// deletes, parameter edits, moves, undo and redo — with a save and reload after every hundred that
// must give no error and the same preset. Then the two bugs the issue names, one by one: a settings
// edit cannot reach a zero light or an out-of-range height or level, and adds and pastes stop at
// the node, link and id limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "core/edit_commands.h"
#include "core/graph_builder.h"
#include "core/limits.h"
#include "core/node_def.h"
#include "core/preset.h"
#include "core/settings_table.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

// Reloads the saved text: it must load without errors and give the same preset.
void expectReloads(const Preset& p, const std::string& context) {
    const PresetLoad load = parsePreset(serializePreset(p), "edited.json");
    for (const Diagnostic& d : load.diagnostics) ADD_FAILURE() << context << ": " << formatDiagnostic(d);
    ASSERT_TRUE(load.preset) << context;
    EXPECT_TRUE(load.preset->graph == p.graph) << context;
    EXPECT_TRUE(load.preset->editor == p.editor) << context;
}

void expectWithinLimits(const Preset& p, const std::string& context) {
    ASSERT_LE(p.graph.nodes.size(), limits::kNodes) << context;
    ASSERT_LE(p.graph.links.size(), limits::kLinks) << context;
    std::vector<NodeId> ids;
    for (const Node& n : p.graph.nodes) {
        ASSERT_GE(n.id, 1) << context;
        ASSERT_LE(n.id, limits::kMaxNodeId) << context;
        ids.push_back(n.id);
    }
    std::sort(ids.begin(), ids.end());
    ASSERT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end()) << context << ": a node id twice";
}

class RandomEdits {
public:
    explicit RandomEdits(unsigned seed) : rng_(seed) {}

    // One random edit; whether it applied does not matter, only that a refused one changed nothing.
    void step(Preset& p, CommandStack& stack, std::string& what) {
        const int kind = pick(0, 99);
        Status status;
        const std::string before = refusalCheck_ ? serializePreset(p) : std::string();
        bool tried = true, applied = false;
        if (kind < 18) {
            const SettingDef& d = settingDefs()[static_cast<std::size_t>(pick(0, int(settingDefs().size()) - 1))];
            MaterialSettings s = p.graph.settings;
            d.set(s, settingValue(d));
            what = "set " + std::string(d.key);
            applied = (status = stack.execute(p, makeSetSettings(s, std::string(d.key)))).ok();
        } else if (kind < 32) {
            const auto& library = nodeLibrary();
            const std::string type = library[static_cast<std::size_t>(pick(0, int(library.size()) - 1))].type;
            what = "add " + type;
            applied = (status = stack.execute(p, makeAddNode(type, point()))).ok();
        } else if (kind < 40) {
            std::set<NodeId> chosen = someNodes(p, chance(0.15) ? p.graph.nodes.size() : std::size_t(pick(1, 6)));
            what = "paste " + std::to_string(chosen.size());
            applied = (status = stack.execute(p, makePaste(copyNodes(p, chosen), point()))).ok();
        } else if (kind < 54) {
            const Link link = randomLink(p);
            what = "link " + std::to_string(link.from.node) + "." + link.from.pin + " -> " + std::to_string(link.to.node) + "." + link.to.pin;
            applied = (status = stack.execute(p, makeConnect(link))).ok();
        } else if (kind < 58) {
            PinRef input = p.graph.links.empty() || chance(0.2) ? randomLink(p).to
                                                                : p.graph.links[index(p.graph.links.size())].to;
            what = "unlink";
            applied = (status = stack.execute(p, makeDisconnect(input))).ok();
        } else if (kind < 66) {
            // Mostly a few nodes, sometimes half the graph, so it keeps growing and shrinking.
            const std::size_t count = chance(0.15) ? p.graph.nodes.size() / 2 : std::size_t(pick(1, 3));
            std::set<NodeId> chosen = someNodes(p, count);
            if (chance(0.1)) chosen.insert(pick(1, limits::kMaxNodeId + 10));  // maybe no such node
            what = "delete " + std::to_string(chosen.size());
            applied = (status = stack.execute(p, makeRemoveNodes(chosen))).ok();
        } else if (kind < 80) {
            tried = setParam(p, stack, what, applied, status);
        } else if (kind < 84) {
            std::map<NodeId, CanvasPoint> moves;
            for (NodeId id : someNodes(p, std::size_t(pick(1, 4)))) moves[id] = point();
            what = "move";
            applied = (status = stack.execute(p, makeMoveNodes(moves))).ok();
        } else if (kind < 94) {
            what = "undo";
            tried = false;
            stack.undo(p);
        } else if (kind < 98) {
            what = "redo";
            tried = false;
            stack.redo(p);
        } else {
            what = "close merge";
            tried = false;
            stack.closeMerge();
        }
        if (chance(0.3)) stack.closeMerge();  // a widget released
        if (tried) (applied ? applied_ : refused_)++;
        if (tried && !applied && status.error().code == ErrorCode::Limit) ++atLimit_;
        if (tried && !applied && refusalCheck_) {
            EXPECT_EQ(serializePreset(p), before) << what << " was refused (" << status.error().message << ") but changed the preset";
        }
    }

    int applied() const { return applied_; }
    int refused() const { return refused_; }
    int refusedAtLimit() const { return atLimit_; }  // adds and pastes refused by limits::kNodes or kLinks
    void checkRefusals(bool on) { refusalCheck_ = on; }

private:
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
    std::size_t index(std::size_t size) { return static_cast<std::size_t>(pick(0, int(size) - 1)); }
    CanvasPoint point() { return {uniform(-5000, 5000), uniform(-5000, 5000)}; }

    // In range, at an end, past an end, far out, or not a number at all.
    double number(double lo, double hi) {
        const double span = std::max(hi - lo, 1.0);
        switch (pick(0, 9)) {
            case 0: return lo;
            case 1: return hi;
            case 2: return lo - uniform(0, span);
            case 3: return hi + uniform(0, span);
            case 4: return chance(0.5) ? 1e300 : -1e300;
            case 5: return std::numeric_limits<double>::quiet_NaN();
            case 6: return chance(0.5) ? HUGE_VAL : -HUGE_VAL;
            case 7: return 0.0;
            default: return uniform(lo, hi);
        }
    }

    SettingValue settingValue(const SettingDef& d) {
        SettingValue v{0, 0, 0};
        switch (d.type) {
            case SettingType::Bool: v[0] = pick(0, 1); break;
            case SettingType::Choice: v[0] = pick(-1, int(d.choices.size())); break;  // one past each end
            case SettingType::Patches:
                if (chance(0.2)) break;  // {0, 0}: the surface's default grid
                for (int c = 0; c < 2; ++c) v[static_cast<std::size_t>(c)] = std::round(std::clamp(number(d.min, d.max), -1e6, 1e6));
                break;
            case SettingType::Direction:
                if (chance(0.2)) break;  // (0, 0, 0)
                for (int c = 0; c < 3; ++c) v[static_cast<std::size_t>(c)] = chance(0.3) ? 0.0 : number(-1.0, 1.0);
                break;
            case SettingType::Integer: v[0] = std::round(std::clamp(number(d.min, d.max), -1e6, 1e6)); break;
            case SettingType::Number: v[0] = number(d.min, d.max); break;
        }
        return v;
    }

    std::set<NodeId> someNodes(const Preset& p, std::size_t count) {
        std::set<NodeId> out;
        if (p.graph.nodes.empty()) return out;
        for (std::size_t i = 0; i < count; ++i) out.insert(p.graph.nodes[index(p.graph.nodes.size())].id);
        return out;
    }

    // Real pins of real nodes mostly (legal or a type mismatch or a cycle), sometimes a missing pin or node.
    Link randomLink(const Preset& p) {
        Link l{{pick(1, 50), "out"}, {pick(1, 50), "a"}};
        if (p.graph.nodes.empty()) return l;
        const Node& from = p.graph.nodes[index(p.graph.nodes.size())];
        const Node& to = p.graph.nodes[index(p.graph.nodes.size())];
        const NodeDef* fromDef = findNodeDef(from.type);
        const NodeDef* toDef = findNodeDef(to.type);
        l.from.node = chance(0.95) ? from.id : pick(1, 3000);
        l.to.node = chance(0.95) ? to.id : pick(1, 3000);
        if (fromDef && !fromDef->outputs.empty() && chance(0.95)) l.from.pin = fromDef->outputs[index(fromDef->outputs.size())].name;
        else l.from.pin = "no_such_pin";
        if (toDef && !toDef->inputs.empty() && chance(0.95)) l.to.pin = toDef->inputs[index(toDef->inputs.size())].name;
        else l.to.pin = "nope";
        return l;
    }

    bool setParam(Preset& p, CommandStack& stack, std::string& what, bool& applied, Status& status) {
        what = "set param";
        if (p.graph.nodes.empty()) return false;
        const Node& n = p.graph.nodes[index(p.graph.nodes.size())];
        const NodeDef* def = findNodeDef(n.type);
        if (!def || def->params.empty()) return false;
        const ParamDef& pd = def->params[index(def->params.size())];
        ParamValue v = p.graph.param(n, pd.name);
        if (pd.type == ParamType::String) {
            const std::size_t length = chance(0.1) ? std::size_t(pd.max) + 1 : std::size_t(pick(0, 12));
            std::string text;
            for (std::size_t i = 0; i < length; ++i) text += static_cast<char>(chance(0.02) ? pick(1, 31) : pick('a', 'z'));
            v.text = text;
        } else {
            const bool integral = pd.type == ParamType::Int || pd.type == ParamType::Enum;
            for (int c = 0; c < componentCount(pd.type); ++c) {
                double x = number(pd.min, pd.max);
                if (integral && chance(0.8) && std::isfinite(x)) x = std::round(x);  // else maybe fractional
                v.number[static_cast<std::size_t>(c)] = x;
            }
        }
        what = "set " + n.type + "." + pd.name;
        applied = (status = stack.execute(p, makeSetParam(n.id, pd.name, v))).ok();
        return true;
    }

    std::mt19937 rng_;
    int applied_ = 0, refused_ = 0, atLimit_ = 0;
    bool refusalCheck_ = false;
};

Node constantNode(NodeId id) {
    Node n;
    n.id = id;
    n.type = "constant";
    for (const ParamDef& pd : findNodeDef(n.type)->params) n.params[pd.name] = pd.defaultValue;
    return n;
}

Preset startingPreset() {
    Preset p;
    p.description = "random edits";
    p.graph = thesisMarble();
    // A node near the id limit, as a loaded file may have: adds and pastes then cross it.
    p.graph.nodes.push_back(constantNode(limits::kMaxNodeId - 40));
    for (const Node& n : p.graph.nodes) p.editor.nodePositions[n.id] = {n.id % 1000 * 10.0, 0.0};
    return p;
}

TEST(RandomEdits, TenThousandEditsAlwaysSaveAFileThatReloads) {
    constexpr unsigned kSeed = 16'002;  // issue #16, item 2
    constexpr int kEdits = 10'000, kEvery = 100;
    Preset p = startingPreset();
    CommandStack stack;
    RandomEdits edits(kSeed);
    std::size_t largest = 0;
    NodeId highestId = 0;
    for (int i = 1; i <= kEdits; ++i) {
        // Refused edits are checked to change nothing on a twentieth of the run (a serialization each).
        edits.checkRefusals(i % 20 == 0);
        std::string what;
        edits.step(p, stack, what);
        const std::string context = "seed " + std::to_string(kSeed) + ", edit " + std::to_string(i) + " (" + what + ")";
        expectWithinLimits(p, context);
        if (testing::Test::HasFatalFailure()) return;
        largest = std::max(largest, p.graph.nodes.size());
        for (const Node& n : p.graph.nodes) highestId = std::max(highestId, n.id);
        if (i % kEvery == 0) {
            expectReloads(p, context);
            if (testing::Test::HasFailure()) return;
        }
    }
    std::printf("random edits (seed %u): %d applied, %d refused (%d at a node or link limit), largest graph %zu nodes\n", kSeed,
                edits.applied(), edits.refused(), edits.refusedAtLimit(), largest);
    // The run reached what it is meant to test: both sides of every limit, many edits applied and refused.
    EXPECT_GT(largest, limits::kNodes * 3 / 4);
    EXPECT_GT(edits.refusedAtLimit(), 0);
    EXPECT_EQ(highestId, limits::kMaxNodeId);
    EXPECT_GT(edits.applied(), kEdits / 3);
    EXPECT_GT(edits.refused(), kEdits / 10);
    // Every step undoes back to the start.
    stack.jumpTo(p, 0);
    EXPECT_EQ(serializePreset(p), serializePreset(startingPreset()));
}

// [SECTION] The settings bug: the preview's light drag, the script's set_setting
TEST(SettingsEdits, TheLightCannotBeDraggedToZero) {
    Preset p = startingPreset();
    CommandStack stack;
    // The preview's light drag: each frame an edit, merged into one step.
    MaterialSettings s = p.graph.settings;
    for (const auto& light : {std::array<double, 3>{0.2, 0.1, 0.3}, {0.0, 0.1, 0.0}, {0.0, 0.0, 0.0}}) {
        s.lightDirection = light;
        const bool zero = light == std::array<double, 3>{0.0, 0.0, 0.0};
        const Status set = stack.execute(p, makeSetSettings(s, "lightDirection"));
        EXPECT_EQ(set.ok(), !zero);
        if (zero) {
            ASSERT_TRUE(test::failedWith(set, ErrorCode::ParamRule));
            EXPECT_NE(set.error().message.find("(0, 0, 0)"), std::string::npos) << set.error().message;
        }
    }
    EXPECT_EQ(p.graph.settings.lightDirection, (std::array<double, 3>{0.0, 0.1, 0.0}));  // the last accepted
    EXPECT_EQ(stack.size(), 1u);
    expectReloads(p, "after the drag");
}

// What the script's set_setting does (app/editor/script.cpp): the value from JSON through the table,
// then the inspector's edit.
Status scriptSetSetting(Preset& p, CommandStack& stack, const std::string& name, const nlohmann::json& value) {
    const SettingDef* d = findSetting(name);
    if (!d) return Diagnostic::error(ErrorCode::UnknownParam, "no setting '" + name + "'");
    const Result<SettingValue> v = settingValueFromJson(*d, value);
    if (!v) return v.error();
    MaterialSettings s = p.graph.settings;
    d->set(s, *v);
    return stack.execute(p, makeSetSettings(s, std::string(d->key)));
}

TEST(SettingsEdits, TheScriptsOutOfRangeHeightsAndLevelsAreClampedAsTheInspectorWould) {
    Preset p = startingPreset();
    CommandStack stack;
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "height_scale", 1e6)));
    EXPECT_EQ(p.graph.settings.heightScale, limits::kHeightScale);
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "height_scale", -3)));
    EXPECT_EQ(p.graph.settings.heightScale, 0.0);
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "tess_inner", 1000)));
    EXPECT_EQ(p.graph.settings.tessInner, limits::kTessLevel);
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "tess_outer", -5)));
    EXPECT_EQ(p.graph.settings.tessOuter, 1);
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "tess_outer", 1'000'000'000'000LL)));  // no int overflow on the way
    EXPECT_EQ(p.graph.settings.tessOuter, limits::kTessLevel);
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "pom_max_samples", 100000)));
    EXPECT_EQ(p.graph.settings.pomMaxSamples, limits::kPomSamples);
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "light_direction", {1e30, 0, 0})));
    EXPECT_EQ(p.graph.settings.lightDirection[0], limits::kLightDirection);
    expectReloads(p, "after the clamped edits");
    // What no clamp fixes is refused with the loader's reason, and nothing changes.
    ASSERT_TRUE(test::succeeded(scriptSetSetting(p, stack, "pom_max_samples", 10)));
    const std::string before = serializePreset(p);
    const std::size_t steps = stack.size();
    const Status above = scriptSetSetting(p, stack, "pom_min_samples", 300);  // clamped to 256, still above 10
    ASSERT_TRUE(test::failedWith(above, ErrorCode::ParamRule));
    EXPECT_NE(above.error().message.find("pomMinSamples (256) is above pomMaxSamples (10)"), std::string::npos) << above.error().message;
    EXPECT_TRUE(test::failedWith(scriptSetSetting(p, stack, "light_direction", {0, 0, 0}), ErrorCode::ParamRule));
    EXPECT_TRUE(test::failedWith(scriptSetSetting(p, stack, "patches", {0, 7}), ErrorCode::ParamRange));
    const Status teapot = scriptSetSetting(p, stack, "surface", "teapot");
    ASSERT_TRUE(test::failedWith(teapot, ErrorCode::ParamRange));
    EXPECT_NE(teapot.error().message.find("\"sphere\", \"cylinder\", \"torus\", \"plane\""), std::string::npos) << teapot.error().message;
    EXPECT_TRUE(test::failedWith(scriptSetSetting(p, stack, "tess_inner", 2.5), ErrorCode::Schema));  // not an integer
    EXPECT_TRUE(test::failedWith(scriptSetSetting(p, stack, "height_scale", "high"), ErrorCode::Schema));
    EXPECT_EQ(serializePreset(p), before);
    EXPECT_EQ(stack.size(), steps);
    stack.undo(p);
    EXPECT_EQ(p.graph.settings.pomMaxSamples, limits::kPomSamples);
    expectReloads(p, "after an undo");
}

// [SECTION] The graph-size bug: adds and pastes stop at the loader's limits
Preset fullPreset() {
    Preset p;
    p.graph.addNode("output");
    while (p.graph.nodes.size() < limits::kNodes) p.graph.addNode("constant");
    return p;
}

TEST(GraphLimits, The2049thNodeIsRefusedByAddAndPaste) {
    Preset p = fullPreset();
    ASSERT_EQ(p.graph.nodes.size(), limits::kNodes);
    EXPECT_EQ(p.graph.addNode("constant"), 0);  // Graph itself refuses
    ASSERT_EQ(p.graph.nodes.size(), limits::kNodes);
    CommandStack stack;
    const std::string before = serializePreset(p);
    const Status add = stack.execute(p, makeAddNode("noise", {0, 0}));
    ASSERT_TRUE(test::failedWith(add, ErrorCode::Limit));
    EXPECT_NE(add.error().message.find("2048"), std::string::npos) << add.error().message;
    const Status paste = stack.execute(p, makePaste(copyNodes(p, {2, 3}), {10, 10}));
    ASSERT_TRUE(test::failedWith(paste, ErrorCode::Limit));
    EXPECT_NE(paste.error().message.find("limit of 2048 nodes"), std::string::npos) << paste.error().message;
    EXPECT_EQ(stack.size(), 0u);
    EXPECT_EQ(serializePreset(p), before);
    // One deleted, one fits again, and the file reloads.
    ASSERT_TRUE(test::succeeded(stack.execute(p, makeRemoveNodes({5}))));
    ASSERT_TRUE(test::succeeded(stack.execute(p, makePaste(copyNodes(p, {6}), {10, 10}))));
    EXPECT_EQ(p.graph.nodes.size(), limits::kNodes);
    expectReloads(p, "full graph");
    // A paste that would pass the limit adds none of its nodes.
    ASSERT_TRUE(test::succeeded(stack.execute(p, makeRemoveNodes({7, 8}))));
    EXPECT_TRUE(test::failedWith(stack.execute(p, makePaste(copyNodes(p, {9, 10, 11}), {0, 0})), ErrorCode::Limit));
    EXPECT_EQ(p.graph.nodes.size(), limits::kNodes - 2);
}

TEST(GraphLimits, PastingPastTheLargestIdTakesFreeIdsInRange) {
    Preset p;
    const NodeId out = p.graph.addNode("output");
    const Node high = constantNode(limits::kMaxNodeId - 1);
    p.graph.nodes.push_back(high);
    p.graph.links.push_back({{high.id, "out"}, {out, "displacement"}});
    CommandStack stack;
    const std::string before = serializePreset(p);
    // Three constants: 999 999 is followed by 1 000 000, then the lowest free ids (2 and 3).
    const std::string clip = copyNodes(p, {high.id});
    ASSERT_TRUE(test::succeeded(stack.execute(p, makePaste(clip, {0, 0}))));
    ASSERT_TRUE(test::succeeded(stack.execute(p, makePaste(clip, {0, 0}))));
    ASSERT_TRUE(test::succeeded(stack.execute(p, makeAddNode("noise", {0, 0}))));
    std::vector<NodeId> ids;
    for (const Node& n : p.graph.nodes) ids.push_back(n.id);
    EXPECT_EQ(ids, (std::vector<NodeId>{1, limits::kMaxNodeId - 1, limits::kMaxNodeId, 2, 3}));
    EXPECT_EQ(createdNodes(*stack.current()), std::vector<NodeId>{3});
    expectReloads(p, "ids past the limit");
    stack.jumpTo(p, 0);
    EXPECT_EQ(serializePreset(p), before);
}

TEST(GraphLimits, ALinkPastTheLimitIsRefused) {
    Preset p;
    GraphBuilder b(p.graph);
    const NodeId out = b.add("output"), constant = b.add("constant");
    // Filler links (the command counts them; which pins they name does not matter here).
    while (p.graph.links.size() < limits::kLinks) p.graph.links.push_back({{constant, "out"}, {constant, "nowhere"}});
    CommandStack stack;
    const Status link = stack.execute(p, makeConnect({{constant, "out"}, {out, "displacement"}}));
    ASSERT_TRUE(test::failedWith(link, ErrorCode::Limit));
    EXPECT_NE(link.error().message.find("8192"), std::string::npos) << link.error().message;
    EXPECT_EQ(p.graph.links.size(), limits::kLinks);
    p.graph.links.pop_back();
    EXPECT_TRUE(test::succeeded(stack.execute(p, makeConnect({{constant, "out"}, {out, "displacement"}}))));
    EXPECT_EQ(p.graph.links.size(), limits::kLinks);
}

}  // namespace
}  // namespace relevo
