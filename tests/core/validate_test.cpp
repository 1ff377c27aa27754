// Graph validation: every kind of problem is reported with its node, and the order is deterministic.
#include <gtest/gtest.h>

#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/validate.h"
#include "test_support.h"
#include "tests/support/status.h"

namespace relevo {
namespace {

using test::hasErrorCode;
using test::hasErrorContaining;

// The first diagnostic of this kind.
const Diagnostic* find(const Diagnostics& ds, ErrorCode code) {
    for (const auto& d : ds)
        if (d.code == code) return &d;
    return nullptr;
}

// The diagnostic whose message names this (a pin, a value), to check where it is located.
const Diagnostic* naming(const Diagnostics& ds, const std::string& text) {
    for (const auto& d : ds)
        if (d.message.find(text) != std::string::npos) return &d;
    return nullptr;
}

TEST(Validate, ThesisGraphsAreValid) {
    for (const Graph& g : {thesisLumpy(), thesisMarble(), thesisRidge()}) {
        const ValidatedGraph v = validate(g);
        EXPECT_TRUE(v.ok);
        EXPECT_TRUE(v.diagnostics.empty());
        EXPECT_EQ(v.order.size(), g.nodes.size());
    }
}

TEST(Validate, CycleNamesItsNodes) {
    Graph g;
    GraphBuilder b(g);
    const NodeId a = b.add("add");       // 1
    const NodeId m = b.add("multiply");  // 2
    const NodeId s = b.add("sin");       // 3
    const NodeId out = b.add("output");  // 4
    b.link(a, "out", m, "a").link(m, "out", s, "x").link(s, "out", a, "a");
    b.link(b.constant(1), "out", a, "b").link(b.constant(2), "out", m, "b").link(s, "out", out, "displacement");
    const ValidatedGraph v = validate(g);
    EXPECT_FALSE(v.ok);
    const Diagnostic* d = find(v.diagnostics, ErrorCode::Cycle);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->message, "cycle through nodes 1 → 2 → 3 → 1");
    EXPECT_EQ(d->nodeId, 1);
    EXPECT_TRUE(v.order.empty());
}

TEST(Validate, SelfLoopIsACycle) {
    Graph g;
    GraphBuilder b(g);
    const NodeId a = b.add("abs");
    const NodeId out = b.add("output");
    b.link(a, "out", a, "x").link(a, "out", out, "displacement");
    EXPECT_TRUE(hasErrorCode(validate(g).diagnostics, ErrorCode::Cycle));
    EXPECT_TRUE(hasErrorContaining(validate(g).diagnostics, "cycle through nodes 1 → 1"));
}

TEST(Validate, CycleIsFoundPastADeadEndSuccessor) {
    // Found by fuzzing (tests/fuzz/regressions/preset-self-loop-beside-dead-end.json): node 2 feeds
    // itself and node 1 (a dead end with a smaller id); the walk must not stop at node 1.
    Graph g;
    GraphBuilder b(g);
    const NodeId abs = b.add("abs");
    const NodeId sin = b.add("sin");
    const NodeId out = b.add("output");
    b.link(sin, "out", sin, "x").link(sin, "out", abs, "x").link(sin, "out", out, "displacement");
    const ValidatedGraph v = validate(g);
    EXPECT_FALSE(v.ok);
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::Cycle));
    EXPECT_TRUE(hasErrorContaining(v.diagnostics, "cycle through nodes 2 → 2"));
}

TEST(Validate, UnknownNodeType) {
    Graph g;
    g.nodes.push_back({1, "wobble", {}});
    GraphBuilder b(g);
    b.link(b.constant(0), "out", b.add("output"), "displacement");
    const ValidatedGraph v = validate(g);
    const Diagnostic* d = find(v.diagnostics, ErrorCode::UnknownNodeType);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->message, "unknown node type 'wobble'");
    EXPECT_EQ(d->nodeId, 1);
    EXPECT_EQ(d->pointer, "/nodes/0/type");
}

TEST(Validate, DanglingLinks) {
    Graph g;
    GraphBuilder b(g);
    const NodeId out = b.add("output");
    b.link(7, "out", out, "displacement");                // no node 7
    b.link(b.constant(1), "result", out, "base_color");   // constant has no output 'result'
    b.link(b.constant(1), "out", out, "roughness");       // output has no input 'roughness'
    const ValidatedGraph v = validate(g);
    int links = 0;
    for (const Diagnostic& d : v.diagnostics) links += d.code == ErrorCode::Link;
    EXPECT_EQ(links, 3);
    EXPECT_TRUE(hasErrorContaining(v.diagnostics, "dangling link: source node 7 does not exist"));
    EXPECT_TRUE(hasErrorContaining(v.diagnostics, "has no output 'result'"));
    EXPECT_TRUE(hasErrorContaining(v.diagnostics, "has no input 'roughness'"));
    ASSERT_NE(naming(v.diagnostics, "roughness"), nullptr);
    EXPECT_EQ(naming(v.diagnostics, "roughness")->pointer, "/links/2/to");
}

TEST(Validate, TypeMismatch) {
    Graph g;
    GraphBuilder b(g);
    const NodeId pos = b.add("position");
    const NodeId out = b.add("output");
    b.link(pos, "out", out, "displacement");  // vec3 into float
    const ValidatedGraph v = validate(g);
    const Diagnostic* d = find(v.diagnostics, ErrorCode::TypeMismatch);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->message, "type mismatch: 1.out is vec3 but 2.displacement takes float (use a 'split' node to pick a component)");
    EXPECT_EQ(d->nodeId, out);
}

TEST(Validate, GenericVec2WithVec3IsAMismatch) {
    Graph g;
    GraphBuilder b(g);
    const NodeId add = b.add("add");
    b.link(b.add("uv"), "out", add, "a").link(b.add("position"), "out", add, "b");
    const NodeId split = b.add("split");
    b.link(add, "out", split, "v");
    const NodeId out = b.add("output");
    b.link(split, "x", out, "displacement");
    EXPECT_TRUE(hasErrorCode(validate(g).diagnostics, ErrorCode::TypeMismatch));
    EXPECT_TRUE(hasErrorContaining(validate(g).diagnostics, "input 'b' is vec3 but 'a' is vec2"));
}

TEST(Validate, ImplicitSplatIsAllowedAndSpelledOutInOneTable) {
    // float → vec3 by splatting: a constant into split's vec3 input is legal.
    Graph g;
    GraphBuilder b(g);
    const NodeId split = b.add("split");
    b.link(b.constant(2), "out", split, "v");
    b.link(split, "y", b.add("output"), "displacement");
    EXPECT_TRUE(validate(g).ok);
    EXPECT_EQ(conversionBetween(PinType::Float, PinType::Vec3), Conversion::Splat);
    EXPECT_EQ(conversionBetween(PinType::Vec3, PinType::Float), std::nullopt);
    EXPECT_EQ(conversionBetween(PinType::Vec2, PinType::Vec3), std::nullopt);
    EXPECT_EQ(conversionTable().size(), 5u);
}

TEST(Validate, MissingRequiredInput) {
    Graph g;
    GraphBuilder b(g);
    const NodeId out = b.add("output");
    const ValidatedGraph v = validate(g);
    const Diagnostic* d = find(v.diagnostics, ErrorCode::MissingInput);
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d->message.find("missing required input 'displacement'"), std::string::npos) << d->message;
    EXPECT_EQ(d->nodeId, out);
}

// An unlinked math input reads its inline value (a parameter named as the pin), so a constant needs
// no Constant node; linked, the value is ignored.
TEST(Validate, UnlinkedInputsReadTheirInlineValues) {
    Graph g;
    GraphBuilder b(g);
    const NodeId multiply = b.add("multiply"), add = b.add("add");
    b.link(b.add("constant"), "out", multiply, "a");  // 0 · b: b must not matter
    b.set(add, "a", ParamValue::makeVec3(0.25, 0.25, 0.25)).set(add, "b", ParamValue::makeVec3(2.0, 2.0, 2.0));
    b.link(add, "out", b.add("output"), "displacement");
    Diagnostics d;
    auto e = Evaluator::create(g, d);
    ASSERT_TRUE(e) << (d.empty() ? "" : d[0].message);
    EXPECT_DOUBLE_EQ(e->evaluate(SurfacePoint{}).displacement, 2.25);
    const NodeDef& def = *findNodeDef("add");
    ASSERT_GE(def.inputs[1].valueParam, 0);
    EXPECT_EQ(def.params[static_cast<std::size_t>(def.inputs[1].valueParam)].name, "b");
    EXPECT_TRUE(def.params[static_cast<std::size_t>(def.inputs[1].valueParam)].inputValue);
    const NodeId mix = b.add("mix");
    b.set(mix, "t", ParamValue::makeVec3(7.0, 7.0, 7.0));  // out of nothing's range: 1e6 is the limit
    EXPECT_TRUE(validate(g).ok);
    b.set(mix, "t", ParamValue::makeVec3(2e6, 0, 0));
    EXPECT_TRUE(hasErrorCode(validate(g).diagnostics, ErrorCode::ParamRange));
    EXPECT_TRUE(hasErrorContaining(validate(g).diagnostics, "expected number in"));
}

TEST(Validate, NoOutputAndTwoOutputs) {
    Graph none;
    none.addNode("noise");
    EXPECT_TRUE(hasErrorCode(validate(none).diagnostics, ErrorCode::Output));
    EXPECT_TRUE(hasErrorContaining(validate(none).diagnostics, "no material output"));
    Graph two = thesisLumpy();
    GraphBuilder b(two);
    b.link(b.constant(0), "out", b.add("output"), "displacement");
    EXPECT_TRUE(hasErrorCode(validate(two).diagnostics, ErrorCode::Output));
    EXPECT_TRUE(hasErrorContaining(validate(two).diagnostics, "more than one material output"));
}

TEST(Validate, InputTakesAtMostOneLink) {
    Graph g = thesisLumpy();
    GraphBuilder b(g);
    b.link(b.constant(0), "out", 2, "displacement");
    EXPECT_TRUE(hasErrorCode(validate(g).diagnostics, ErrorCode::Link));
    EXPECT_TRUE(hasErrorContaining(validate(g).diagnostics, "takes at most one link"));
}

TEST(Validate, DuplicateIdsAndParameters) {
    Graph g = thesisLumpy();
    g.nodes.push_back({1, "constant", {}});
    g.findNode(1)->params["octaves"] = ParamValue::makeInt(3);  // noise has no octaves
    g.nodes[0].params["frequency"] = ParamValue::makeFloat(5000);
    const ValidatedGraph v = validate(g);
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::Schema));
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::UnknownParam));
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::ParamRange));
    EXPECT_TRUE(hasErrorContaining(v.diagnostics, "duplicate node id 1"));
    EXPECT_TRUE(hasErrorContaining(v.diagnostics, "has no parameter 'octaves'"));
    EXPECT_TRUE(hasErrorContaining(v.diagnostics, "expected number in [0, 1000], got 5000"));
}

TEST(Validate, NodeLevelParameterRules) {
    Graph g;
    GraphBuilder b(g);
    const NodeId remap = b.add("remap");
    b.set(remap, "inMax", ParamValue::makeFloat(0));
    b.link(b.constant(1), "out", remap, "x").link(remap, "out", b.add("output"), "displacement");
    EXPECT_TRUE(hasErrorCode(validate(g).diagnostics, ErrorCode::ParamRule));
    EXPECT_TRUE(hasErrorContaining(validate(g).diagnostics, "remap needs inMin ≠ inMax"));
}

TEST(Validate, ReportsEveryProblemNotJustTheFirst) {
    Graph g;
    g.nodes.push_back({1, "wobble", {}});
    GraphBuilder b(g);
    const NodeId add = b.add("add");
    b.link(9, "out", add, "a");
    b.set(add, "octaves", ParamValue::makeInt(3));
    const ValidatedGraph v = validate(g);
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::UnknownNodeType));
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::Link));
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::UnknownParam));
    EXPECT_TRUE(hasErrorCode(v.diagnostics, ErrorCode::Output));
}

TEST(Validate, OrderIsTopologicalAndIndependentOfFileOrder) {
    Graph g = thesisMarble();
    const ValidatedGraph v = validate(g);
    ASSERT_TRUE(v.ok);
    std::map<NodeId, std::size_t> rank;
    for (std::size_t i = 0; i < v.order.size(); ++i) rank[v.order[i]] = i;
    for (const Link& l : g.links) EXPECT_LT(rank[l.from.node], rank[l.to.node]);
    // Reversing the node and link lists changes nothing.
    Graph reversed = g;
    std::reverse(reversed.nodes.begin(), reversed.nodes.end());
    std::reverse(reversed.links.begin(), reversed.links.end());
    EXPECT_EQ(validate(reversed).order, v.order);
    // Ties go to the smaller id: the sources come first in id order.
    EXPECT_EQ(v.order.front(), 1);
}

}  // namespace
}  // namespace relevo
