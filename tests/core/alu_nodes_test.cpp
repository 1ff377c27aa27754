// The cheap ALU node types (core/nodes/shaping_nodes.cpp, vector_math_nodes.cpp, pattern_nodes.cpp,
// color_nodes.cpp) against values computed by hand, and their cross-parameter rules. Derivatives,
// bounds and the GPU twins are checked for every type by derivative_test, bounds_test and the render tests.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/graph_builder.h"
#include "core/validate.h"
#include "test_support.h"

namespace relevo {
namespace {

constexpr double kPi = std::numbers::pi;

SurfacePoint at(double x, double y, double z, double u = 0.25, double v = 0.75) {
    SurfacePoint p;
    p.position = {x, y, z};
    p.uv = {u, v};
    p.normal = {0, 0, 1};
    return p;
}

// A node of the given type fed by constants on its named inputs.
struct Rig {
    Graph g;
    NodeId node;
    explicit Rig(const std::string& type) { node = g.addNode(type); }
    Rig& feed(const std::string& pin, double value) {
        GraphBuilder b(g);
        b.link(b.constant(value), "out", node, pin);
        return *this;
    }
    Rig& feedVec3(const std::string& pin, double x, double y, double z) {
        GraphBuilder b(g);
        const NodeId c = b.add("constant_vec3");
        b.set(c, "value", ParamValue::makeVec3(x, y, z)).link(c, "out", node, pin);
        return *this;
    }
    Rig& set(const std::string& param, ParamValue v) {
        g.findNode(node)->params[param] = std::move(v);
        return *this;
    }
    Rig& number(const std::string& param, double v) { return set(param, ParamValue::makeFloat(v)); }
    Rig& choice(const std::string& param, int v) { return set(param, ParamValue::makeEnum(v)); }
    Value run(const SurfacePoint& p = at(0.1, 0.2, 0.3), int output = 0) const {
        Graph copy = g;
        GraphBuilder b(copy);
        b.link(b.constant(0), "out", b.add("output"), "displacement");
        return test::evaluatorFor(copy).evaluateNode(p, node).at(static_cast<std::size_t>(output));
    }
    double scalar(const SurfacePoint& p = at(0.1, 0.2, 0.3), int output = 0) const { return run(p, output)[0]; }
};

double shaped(const std::string& type, double x, std::initializer_list<std::pair<const char*, double>> params = {}) {
    Rig r(type);
    r.feed(type == "map_range" ? "value" : "x", x);
    for (const auto& [name, v] : params) {
        const ParamDef& def = findNodeDef(type)->params[static_cast<std::size_t>(findNodeDef(type)->paramIndex(name))];
        if (def.type == ParamType::Int) r.set(name, ParamValue::makeInt(int(v)));
        else if (def.type == ParamType::Enum) r.choice(name, int(v));
        else r.number(name, v);
    }
    return r.scalar();
}

void expectVec3(const Value& v, double x, double y, double z, double tolerance = 1e-12) {
    EXPECT_NEAR(v[0], x, tolerance);
    EXPECT_NEAR(v[1], y, tolerance);
    EXPECT_NEAR(v[2], z, tolerance);
}

TEST(AluNodes, Smoothstep) {
    EXPECT_DOUBLE_EQ(shaped("smoothstep", 0.25), 0.15625);
    EXPECT_DOUBLE_EQ(shaped("smoothstep", -3.0), 0.0);
    EXPECT_DOUBLE_EQ(shaped("smoothstep", 7.0), 1.0);
    EXPECT_DOUBLE_EQ(shaped("smoothstep", 0.25, {{"edge0", 1.0}, {"edge1", 0.0}}), 0.84375);  // falling
    EXPECT_DOUBLE_EQ(shaped("smoothstep", 3.0, {{"edge0", 2.0}, {"edge1", 6.0}}), 0.15625);
}

TEST(AluNodes, StepFractFloorModulo) {
    EXPECT_EQ(shaped("step", 0.5), 1.0);  // from the edge on
    EXPECT_EQ(shaped("step", 0.49), 0.0);
    EXPECT_DOUBLE_EQ(shaped("fract", -0.25), 0.75);
    EXPECT_DOUBLE_EQ(shaped("fract", 2.5), 0.5);
    EXPECT_EQ(shaped("floor", -0.25), -1.0);
    EXPECT_EQ(shaped("floor", 3.0), 3.0);
    EXPECT_DOUBLE_EQ(shaped("modulo", -1.0, {{"divisor", 3.0}}), 2.0);  // floored, as GLSL mod
    EXPECT_DOUBLE_EQ(shaped("modulo", 5.0, {{"divisor", -3.0}}), -1.0);
    EXPECT_DOUBLE_EQ(shaped("modulo", 7.5, {{"divisor", 2.0}}), 1.5);
}

TEST(AluNodes, Terrace) {
    EXPECT_DOUBLE_EQ(shaped("terrace", 0.3, {{"steps", 4}, {"smoothness", 0.0}}), 0.25);  // a staircase
    EXPECT_DOUBLE_EQ(shaped("terrace", 0.3, {{"steps", 4}, {"smoothness", 0.5}}), 0.25);  // on the flat
    EXPECT_DOUBLE_EQ(shaped("terrace", 0.4375, {{"steps", 4}, {"smoothness", 0.5}}), 0.375);  // mid-riser
    EXPECT_NEAR(shaped("terrace", 0.5 - 1e-9, {{"steps", 4}, {"smoothness", 0.5}}), 0.5, 1e-8);  // continuous
    EXPECT_DOUBLE_EQ(shaped("terrace", 0.5, {{"steps", 4}, {"smoothness", 1.0}}), 0.5);
    EXPECT_DOUBLE_EQ(shaped("terrace", -0.125, {{"steps", 2}, {"smoothness", 0.5}}), -0.25);  // k = −¼: ⌊k⌋ = −1, halfway up
}

TEST(AluNodes, MapRangeLikeBlender) {
    const std::initializer_list<std::pair<const char*, double>> to10to20 = {{"to_min", 10.0}, {"to_max", 20.0}};
    EXPECT_DOUBLE_EQ(shaped("map_range", 0.25, to10to20), 12.5);
    EXPECT_DOUBLE_EQ(shaped("map_range", 2.0, to10to20), 20.0);  // clamped by default
    EXPECT_DOUBLE_EQ(shaped("map_range", 2.0, {{"to_min", 10.0}, {"to_max", 20.0}, {"clamp", 0}}), 30.0);
    EXPECT_DOUBLE_EQ(shaped("map_range", 0.5, {{"to_min", 10.0}, {"to_max", 20.0}, {"interpolation_type", 1}}), 15.0);  // ⌊2.5⌋ / 4
    EXPECT_DOUBLE_EQ(shaped("map_range", 0.7, {{"to_min", 10.0}, {"to_max", 20.0}, {"interpolation_type", 1}}), 17.5);  // ⌊3.5⌋ / 4
    EXPECT_DOUBLE_EQ(shaped("map_range", 0.25, {{"to_min", 10.0}, {"to_max", 20.0}, {"interpolation_type", 2}}), 11.5625);
    EXPECT_DOUBLE_EQ(shaped("map_range", 0.5, {{"to_min", 10.0}, {"to_max", 20.0}, {"interpolation_type", 3}}), 15.0);
    EXPECT_DOUBLE_EQ(shaped("map_range", 0.25, {{"to_min", 10.0}, {"to_max", 20.0}, {"interpolation_type", 3}}), 11.03515625);
    // from_min > from_max reverses, in the smooth modes too (Blender's 1 − smoothstep(from_max, from_min, x)).
    EXPECT_DOUBLE_EQ(shaped("map_range", 0.75, {{"from_min", 1.0}, {"from_max", 0.0}, {"interpolation_type", 2}}), 0.15625);
}

TEST(AluNodes, VectorMath) {
    EXPECT_EQ(Rig("dot_product").feedVec3("a", 1, 2, 3).feedVec3("b", 4, 5, 6).scalar(), 32.0);
    expectVec3(Rig("cross_product").feedVec3("a", 1, 0, 0).feedVec3("b", 0, 1, 0).run(), 0, 0, 1);
    expectVec3(Rig("cross_product").feedVec3("a", 1, 2, 3).feedVec3("b", 4, 5, 6).run(), -3, 6, -3);
    EXPECT_EQ(Rig("length").feedVec3("v", 3, 4, 0).scalar(), 5.0);
    EXPECT_EQ(Rig("distance").feedVec3("a", 1, 1, 1).feedVec3("b", 1, 4, 5).scalar(), 5.0);
    expectVec3(Rig("normalize").feedVec3("v", 0, 3, 4).run(), 0, 0.6, 0.8);
    expectVec3(Rig("normalize").feedVec3("v", 0, 0, 0).run(), 0, 0, 0);  // the zero vector gives 0
    expectVec3(Rig("vector_scale").feedVec3("v", 1, 2, 3).feed("scale", -2).run(), -2, -4, -6);
    expectVec3(Rig("vector_scale").feedVec3("v", 1, 2, 3).run(), 1, 2, 3);  // unlinked scale: 1
}

TEST(AluNodes, VectorRotateIsRodrigues) {
    // A quarter turn about z (given unnormalised) through the origin, then through (1, 1, 0).
    expectVec3(Rig("vector_rotate").feedVec3("vector", 1, 0, 0).feed("angle", kPi / 2).set("axis", ParamValue::makeVec3(0, 0, 5)).run(),
               0, 1, 0);
    expectVec3(Rig("vector_rotate").feedVec3("vector", 2, 1, 0).feedVec3("center", 1, 1, 0).feed("angle", kPi / 2).run(), 1, 2, 0);
    // A third of a turn about (1, 1, 1) cycles the axes; lengths are kept.
    expectVec3(Rig("vector_rotate").feedVec3("vector", 1, 0, 0).feed("angle", 2 * kPi / 3).set("axis", ParamValue::makeVec3(1, 1, 1)).run(),
               0, 1, 0);
    // Unlinked: the position, angle 0 (the identity).
    expectVec3(Rig("vector_rotate").run(at(0.3, -0.4, 0.5)), 0.3, -0.4, 0.5);
}

TEST(AluNodes, CheckerParityLikeBlender) {
    auto checker = [](double x, double y, double z, int output) {
        return Rig("checker").number("scale", 1.0).run(at(x, y, z), output);
    };
    EXPECT_EQ(checker(0.5, 0.5, 0.5, 1)[0], 0.0);  // ⌊⌋ sum 0: even, color2
    expectVec3(checker(0.5, 0.5, 0.5, 0), 0.2, 0.2, 0.2);
    EXPECT_EQ(checker(1.5, 0.5, 0.5, 1)[0], 1.0);  // odd: color1
    expectVec3(checker(1.5, 0.5, 0.5, 0), 0.8, 0.8, 0.8);
    EXPECT_EQ(checker(-0.5, 0.5, 0.5, 1)[0], 1.0);  // ⌊−0.5⌋ = −1: odd
    EXPECT_EQ(checker(1.5, 1.5, -0.5, 1)[0], 1.0);
    EXPECT_EQ(checker(1.0, 0.0, 0.0, 1)[0], 1.0);  // a face belongs to the cell above it
    EXPECT_EQ(Rig("checker").run(at(0.1, 0.1, 0.1), 1)[0], 0.0);  // default scale 5: ⌊0.5⌋ · 3 = 0
}

TEST(AluNodes, BricksHaveMortarAndABevel) {
    auto bricks = [](double u, double v, int output) {
        return Rig("bricks").number("scale", 1.0).run(at(0, 0, 0, u, v), output);
    };
    // Brick width 0.5, row height 0.25; row 0 is an offset row (shifted by 0.25).
    EXPECT_EQ(bricks(0.125, 0.125, 1)[0], 1.0);  // 0.125 from every edge: beyond mortar 0.02 + bevel 0.1
    EXPECT_EQ(bricks(0.125, 0.001, 1)[0], 0.0);  // in the mortar
    expectVec3(bricks(0.125, 0.001, 0), 0.75, 0.72, 0.65);
    EXPECT_NEAR(bricks(0.125, 0.07, 1)[0], 0.5, 1e-12);  // halfway up the bevel: smoothstep(0.5)
    EXPECT_EQ(bricks(0.25, 0.125, 1)[0], 0.0);  // the joint of the shifted row (x + 0.25 = 0.5)
    EXPECT_EQ(bricks(0.5, 0.375, 1)[0], 0.0);   // the joint of the unshifted row 1
    const Value brick = bricks(0.125, 0.125, 0);
    for (int c = 0; c < 3; ++c) {  // a mix of color1 and color2
        EXPECT_GE(brick[c], std::min(std::array{0.6, 0.22, 0.12}[c], std::array{0.45, 0.15, 0.08}[c]) - 1e-12);
        EXPECT_LE(brick[c], std::max(std::array{0.6, 0.22, 0.12}[c], std::array{0.45, 0.15, 0.08}[c]) + 1e-12);
    }
}

TEST(AluNodes, HexTiles) {
    const double h = std::sqrt(3.0) / 2;
    auto hex = [](double u, double v, int output) { return Rig("hex_tiles").number("scale", 1.0).run(at(0, 0, 0, u, v), output)[0]; };
    EXPECT_NEAR(hex(0.5, h, 1), 0.5, 1e-12);  // a centre
    EXPECT_NEAR(hex(1.0, 2 * h, 1), 0.5, 1e-12);  // a centre of the other sub-lattice
    EXPECT_NEAR(hex(0.999, h, 1), 0.001, 1e-12);  // next to a flat side
    EXPECT_NEAR(hex(0.5, h + 0.3, 1), 0.5 - 0.3 * h, 1e-12);  // towards a vertex-to-vertex axis
    EXPECT_EQ(hex(0.5, h, 0), 1.0);
    EXPECT_EQ(hex(1.0, h, 0), 0.0);  // on the edge: in the gap
    EXPECT_NE(hex(0.5, h, 2), hex(1.5, h, 2));  // neighbours get their own ids
    EXPECT_EQ(hex(0.5, h, 2), hex(0.6, h + 0.1, 2));  // one tile, one id
}

TEST(AluNodes, WaveProfiles) {
    auto wave = [](double x, int profile) {
        return Rig("wave").number("scale", 1.0).choice("wave_profile", profile).run(at(x, 0.3, 0.4))[0];
    };
    EXPECT_NEAR(wave(0.0, 0), 0.0, 1e-15);
    EXPECT_NEAR(wave(kPi / 20, 0), 1.0, 1e-15);  // n = 20x = π
    EXPECT_NEAR(wave(kPi / 20, 1), 0.5, 1e-15);  // saw: n / 2π
    EXPECT_NEAR(wave(kPi / 20, 2), 1.0, 1e-15);  // triangle
    EXPECT_NEAR(wave(kPi / 40, 2), 0.5, 1e-15);
    // Spherical rings: 20 |p|.
    EXPECT_NEAR(Rig("wave").number("scale", 1.0).choice("wave_type", 1).choice("wave_profile", 1).run(at(0.0, 0.3 * kPi / 20, 0.4 * kPi / 20))[0],
                0.25, 1e-12);
}

TEST(AluNodes, GradientTypes) {
    auto gradient = [](int type, double x, double y, double z) { return Rig("gradient_texture").choice("gradient_type", type).run(at(x, y, z))[0]; };
    EXPECT_DOUBLE_EQ(gradient(0, 0.3, 0.9, 0.9), 0.3);
    EXPECT_EQ(gradient(0, 1.7, 0, 0), 1.0);  // clamped
    EXPECT_DOUBLE_EQ(gradient(1, 0.5, 0, 0), 0.25);
    EXPECT_DOUBLE_EQ(gradient(2, 0.5, 0, 0), 0.5);
    EXPECT_DOUBLE_EQ(gradient(2, 0.25, 0, 0), 0.15625);
    EXPECT_DOUBLE_EQ(gradient(3, 0.2, 0.4, 0), 0.3);
    EXPECT_NEAR(gradient(4, 0.3, 0.4, 0), 0.499999, 1e-15);
    EXPECT_NEAR(gradient(5, 0.3, 0.4, 0), 0.499999 * 0.499999, 1e-15);
    EXPECT_DOUBLE_EQ(gradient(6, 1, 0, 0), 0.5);
    EXPECT_DOUBLE_EQ(gradient(6, 0, 1, 0), 0.75);
}

Value mixed(int mode, double fac, std::array<double, 3> a, std::array<double, 3> b, bool clampResult = false) {
    return Rig("mix_color")
        .feed("fac", fac)
        .feedVec3("a", a[0], a[1], a[2])
        .feedVec3("b", b[0], b[1], b[2])
        .choice("blend_type", mode)
        .choice("clamp_result", clampResult ? 1 : 0)
        .run();
}

TEST(AluNodes, MixColorBlendModes) {
    expectVec3(mixed(0, 0.25, {1, 0, 0}, {0, 0, 1}), 0.75, 0, 0.25);
    expectVec3(mixed(0, 3.0, {1, 0, 0}, {0, 0, 1}), 0, 0, 1);  // the factor is clamped by default
    expectVec3(mixed(1, 1.0, {0.2, 0.8, 0.5}, {0.6, 0.4, 0.5}), 0.2, 0.4, 0.5);  // darken
    expectVec3(mixed(2, 1.0, {0.5, 0.5, 0.5}, {0.2, 0.4, 0.6}), 0.1, 0.2, 0.3);  // multiply
    expectVec3(mixed(3, 0.5, {0.2, 0.2, 0.2}, {0.6, 0.2, 0.0}), 0.3, 0.2, 0.2);  // lighten: max(a, b · t)
    expectVec3(mixed(4, 1.0, {0.5, 0.5, 0.0}, {0.5, 0.0, 0.0}), 0.75, 0.5, 0.0);  // screen
    expectVec3(mixed(5, 1.0, {0.7, 0.2, 0.0}, {0.6, 0.2, 0.0}, true), 1.0, 0.4, 0.0);  // add, clamped
    expectVec3(mixed(6, 1.0, {0.7, 0.2, 0.0}, {0.6, 0.4, 0.0}), 0.1, -0.2, 0.0);  // subtract
    expectVec3(mixed(7, 1.0, {0.7, 0.2, 0.0}, {0.6, 0.4, 0.0}), 0.1, 0.2, 0.0);  // difference
    expectVec3(mixed(8, 1.0, {0.25, 0.75, 0.5}, {0.5, 0.5, 1.0}), 0.25, 0.75, 1.0);  // overlay, both branches
    // soft light at t = 1: (1 − a) b a + a (1 − (1 − b)(1 − a)), a = 0.5, b = 0.5: 0.125 + 0.375.
    expectVec3(mixed(9, 1.0, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}), 0.5, 0.5, 0.5);
    expectVec3(mixed(9, 1.0, {0.5, 0.0, 1.0}, {1.0, 1.0, 0.0}), 0.75, 0.0, 1.0);
    expectVec3(Rig("mix_color").run(), 0.5, 0.5, 0.5);  // unlinked: grey over grey
}

TEST(AluNodes, HueSaturationValueLikeCycles) {
    auto hsv = [](std::array<double, 3> c, double hue, double saturation, double value, double fac = 1.0) {
        return Rig("hsv").feedVec3("color", c[0], c[1], c[2]).feed("fac", fac).number("hue", hue).number("saturation", saturation).number("value", value).run();
    };
    expectVec3(hsv({0.2, 0.4, 0.6}, 0.5, 1.0, 1.0), 0.2, 0.4, 0.6);  // the neutral settings
    expectVec3(hsv({1.0, 0.0, 0.0}, 0.0, 1.0, 1.0), 0.0, 1.0, 1.0);  // red turned half around: cyan
    expectVec3(hsv({1.0, 0.0, 0.0}, 0.5 + 1.0 / 3.0, 1.0, 1.0), 0.0, 1.0, 0.0);  // a third: green
    expectVec3(hsv({0.2, 0.4, 0.6}, 0.5, 1.0, 0.5), 0.1, 0.2, 0.3);
    expectVec3(hsv({0.2, 0.4, 0.6}, 0.5, 0.0, 1.0), 0.6, 0.6, 0.6);  // no saturation: grey of the value
    expectVec3(hsv({0.2, 0.4, 0.6}, 0.5, 0.0, 1.0, 0.5), 0.4, 0.5, 0.6);  // half of it
}

TEST(AluNodes, CrossParameterRules) {
    auto problems = [](const std::string& type, std::initializer_list<std::pair<const char*, ParamValue>> params) {
        const NodeDef& def = *findNodeDef(type);
        std::vector<ParamValue> values;
        for (const ParamDef& p : def.params) values.push_back(p.defaultValue);
        for (const auto& [name, v] : params) values[static_cast<std::size_t>(def.paramIndex(name))] = v;
        std::vector<std::string> found;
        if (def.checkParams) def.checkParams(values, found);
        return found.size();
    };
    const ParamValue one = ParamValue::makeFloat(1.0);
    EXPECT_EQ(problems("smoothstep", {}), 0u);
    EXPECT_EQ(problems("smoothstep", {{"edge0", one}}), 1u);
    EXPECT_EQ(problems("map_range", {{"from_min", one}}), 1u);
    EXPECT_EQ(problems("modulo", {{"divisor", ParamValue::makeFloat(0.0)}}), 1u);
    EXPECT_EQ(problems("vector_rotate", {{"axis", ParamValue::makeVec3(0, 0, 0)}}), 1u);
    EXPECT_EQ(problems("vector_rotate", {{"axis", ParamValue::makeVec3(0, 1e-9, 0)}}), 0u);
    // validate() reports them at the node.
    Graph g;
    GraphBuilder b(g);
    const NodeId s = b.add("smoothstep");
    b.set(s, "edge0", one).link(b.constant(0.5), "out", s, "x");
    b.link(s, "out", b.add("output"), "displacement");
    const ValidatedGraph v = validate(g);
    EXPECT_FALSE(v.ok);
}

}  // namespace
}  // namespace relevo
