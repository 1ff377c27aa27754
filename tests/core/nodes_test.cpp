// Every node type's CPU implementation against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "core/graph_builder.h"
#include "core/node_builders.h"
#include "core/perlin.h"
#include "test_support.h"

namespace relevo {
namespace {

SurfacePoint at(double x, double y, double z, double u = 0.25, double v = 0.75) {
    SurfacePoint p;
    p.position = {x, y, z};
    p.uv = {u, v};
    p.normal = {0, 0, 1};
    return p;
}

// Evaluates node `node` of graph at p (the graph gets an output fed by a constant so it validates).
std::vector<Value> outputsOf(Graph g, NodeId node, const SurfacePoint& p) {
    GraphBuilder b(g);
    const NodeId out = b.add("output");
    b.link(b.constant(0), "out", out, "displacement");
    return test::evaluatorFor(g).evaluateNode(p, node);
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
    Value run(const SurfacePoint& p = at(0.1, 0.2, 0.3), int output = 0) const {
        return outputsOf(g, node, p).at(static_cast<std::size_t>(output));
    }
};

TEST(Nodes, Inputs) {
    EXPECT_EQ(Rig("position").run(at(1, -2, 3)).v, (std::array<double, 3>{1, -2, 3}));
    EXPECT_EQ(Rig("uv").run(at(0, 0, 0, 0.125, 0.5)).v, (std::array<double, 3>{0.125, 0.5, 0}));
    EXPECT_EQ(Rig("normal").run().v, (std::array<double, 3>{0, 0, 1}));
    EXPECT_EQ(Rig("constant").set("value", ParamValue::makeFloat(-2.5)).run()[0], -2.5);
    EXPECT_EQ(Rig("constant_vec3").set("value", ParamValue::makeVec3(1, 2, 3)).run().v, (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(Rig("color").set("value", ParamValue::makeColor(0.1, 0.2, 0.3)).run().v, (std::array<double, 3>{0.1, 0.2, 0.3}));
    EXPECT_EQ(Rig("parameter").set("value", ParamValue::makeFloat(0.75)).run()[0], 0.75);
}

TEST(Nodes, PerlinNoiseNode) {
    // 0.5 · noise(2 · (1.57, 21, 3.5) + (0, 0, 0)) = 0.5 · noise(3.14, 42, 7)
    Rig r("noise");
    r.set("frequency", ParamValue::makeFloat(2)).set("amplitude", ParamValue::makeFloat(0.5));
    EXPECT_NEAR(r.run(at(1.57, 21, 3.5))[0], 0.5 * 0.13691995878400012, 1e-15);
    // The offset is added after the frequency: noise(1 · (3, 40, 7) + (0.14, 2, 0)).
    Rig o("noise");
    o.set("offset", ParamValue::makeVec3(0.14, 2, 0));
    EXPECT_NEAR(o.run(at(3, 40, 7))[0], 0.13691995878400012, 1e-14);
    // A linked p replaces the position.
    Rig l("noise");
    l.feedVec3("p", 3.14, 42, 7);
    EXPECT_NEAR(l.run(at(0, 0, 0))[0], 0.13691995878400012, 1e-15);
}

TEST(Nodes, FractalSums) {
    const double x = 0.3, y = 0.7, z = 1.9;
    const double n1 = perlinNoise(x, y, z), n2 = perlinNoise(2 * x, 2 * y, 2 * z), n4 = perlinNoise(4 * x, 4 * y, 4 * z);
    Rig fbm("fbm");
    fbm.set("octaves", ParamValue::makeInt(3));
    EXPECT_NEAR(fbm.run(at(x, y, z))[0], n1 + 0.5 * n2 + 0.25 * n4, 1e-15);
    Rig turb("turbulence");
    turb.set("octaves", ParamValue::makeInt(3)).set("amplitude", ParamValue::makeFloat(2));
    EXPECT_NEAR(turb.run(at(x, y, z))[0], 2 * (std::abs(n1) + 0.5 * std::abs(n2) + 0.25 * std::abs(n4)), 1e-15);
    // Ridged, 2 octaves from frequency 1, amplitude 1, gain ½, offset 1:
    // a = (1 − |n1|)², b = (1 − |n2|)²; sum = a·1·1 + b·½·a.
    Rig ridged("ridged_multifractal");
    ridged.set("octaves", ParamValue::makeInt(2)).set("frequency", ParamValue::makeFloat(1)).set("amplitude", ParamValue::makeFloat(1));
    const double a = (1 - std::abs(n1)) * (1 - std::abs(n1)), b = (1 - std::abs(n2)) * (1 - std::abs(n2));
    EXPECT_NEAR(ridged.run(at(x, y, z))[0], a + 0.5 * b * a, 1e-15);
}

TEST(Nodes, Stripes) {
    // x = 0.25, f = 1: t = ½ + ½ sin(π/2) = 1 → 0.5; x = 0: t = ½ → −0.25; x = 0.75: t = 0 → −0.5.
    EXPECT_NEAR(Rig("stripes").feed("x", 0.25).run()[0], 0.5, 1e-15);
    EXPECT_NEAR(Rig("stripes").feed("x", 0.0).run()[0], -0.25, 1e-15);
    EXPECT_NEAR(Rig("stripes").feed("x", 0.75).run()[0], -0.5, 1e-15);
    EXPECT_NEAR(Rig("stripes").feed("x", 0.125).set("frequency", ParamValue::makeFloat(2)).run()[0], 0.5, 1e-15);
}

TEST(Nodes, BinaryMath) {
    EXPECT_EQ(Rig("add").feed("a", 1.5).feed("b", 2).run()[0], 3.5);
    EXPECT_EQ(Rig("subtract").feed("a", 1.5).feed("b", 2).run()[0], -0.5);
    EXPECT_EQ(Rig("multiply").feed("a", 1.5).feed("b", 2).run()[0], 3.0);
    EXPECT_EQ(Rig("divide").feed("a", 1.5).feed("b", 2).run()[0], 0.75);
    EXPECT_EQ(Rig("min").feed("a", 1.5).feed("b", 2).run()[0], 1.5);
    EXPECT_EQ(Rig("max").feed("a", 1.5).feed("b", 2).run()[0], 2.0);
    EXPECT_TRUE(std::isinf(Rig("divide").feed("a", 1).feed("b", 0).run()[0]));
}

TEST(Nodes, GenericTypesSplatScalars) {
    // vec3 + float: the float is splatted, the result is a vec3.
    Rig r("add");
    r.feedVec3("a", 1, 2, 3).feed("b", 10);
    const Value v = r.run();
    EXPECT_EQ(v.type, PinType::Vec3);
    EXPECT_EQ(v.v, (std::array<double, 3>{11, 12, 13}));
    Rig m("mix");
    m.feedVec3("a", 0, 0, 0).feedVec3("b", 4, 8, 12).feed("t", 0.25);
    EXPECT_EQ(m.run().v, (std::array<double, 3>{1, 2, 3}));
}

TEST(Nodes, UnaryMath) {
    EXPECT_EQ(Rig("mix").feed("a", 2).feed("b", 4).feed("t", 0.75).run()[0], 3.5);
    EXPECT_EQ(Rig("clamp").feed("x", 1.7).run()[0], 1.0);
    EXPECT_EQ(Rig("clamp").feed("x", -0.2).set("min", ParamValue::makeFloat(-0.1)).run()[0], -0.1);
    EXPECT_EQ(Rig("abs").feed("x", -0.3).run()[0], 0.3);
    EXPECT_EQ(Rig("reroute").feed("x", -0.3).run()[0], -0.3);  // passes its input on
    EXPECT_EQ(Rig("pow").feed("x", 3).run()[0], 9.0);
    EXPECT_EQ(Rig("pow").feed("x", -3).run()[0], 0.0);  // negative bases clamp to 0
    EXPECT_NEAR(Rig("pow").feed("x", 4).set("exponent", ParamValue::makeFloat(0.5)).run()[0], 2.0, 1e-15);
    EXPECT_NEAR(Rig("sin").feed("x", std::numbers::pi / 6).run()[0], 0.5, 1e-15);
    // remap 0.5 from [0, 2] to [10, 20] → 12.5
    Rig remap("remap");
    remap.feed("x", 0.5).set("inMax", ParamValue::makeFloat(2)).set("outMin", ParamValue::makeFloat(10)).set("outMax", ParamValue::makeFloat(20));
    EXPECT_EQ(remap.run()[0], 12.5);
}

TEST(Nodes, Vectors) {
    Rig split("split");
    split.feedVec3("v", 4, 5, 6);
    EXPECT_EQ(split.run(at(0, 0, 0), 0)[0], 4);
    EXPECT_EQ(split.run(at(0, 0, 0), 1)[0], 5);
    EXPECT_EQ(split.run(at(0, 0, 0), 2)[0], 6);
    Rig combine("combine");
    combine.feed("x", 1).feed("z", 3);  // y unlinked: 0
    EXPECT_EQ(combine.run().v, (std::array<double, 3>{1, 0, 3}));
    Rig t("transform");
    t.set("scale", ParamValue::makeVec3(2, 3, 4)).set("translate", ParamValue::makeVec3(1, 0, -1));
    EXPECT_EQ(t.run(at(1, 1, 1)).v, (std::array<double, 3>{3, 3, 3}));  // unlinked p: the position
}

TEST(Nodes, ImageHeightSamplesLikeGlLinearRepeat) {
    // 2×1 image, values 0 and 1. Texel centres at u = 0.25 and 0.75: between them a linear ramp,
    // outside it wraps (GL_REPEAT): at u = 0 the value is halfway between texel 1 and texel 0.
    ImagePixels px{2, 1, 1, {0.0f, 1.0f}};
    const ImageSampler s(px);
    EXPECT_NEAR(s.sample(0.25, 0.5, 0), 0.0, 1e-12);
    EXPECT_NEAR(s.sample(0.75, 0.5, 0), 1.0, 1e-12);
    EXPECT_NEAR(s.sample(0.5, 0.5, 0), 0.5, 1e-12);
    EXPECT_NEAR(s.sample(0.0, 0.5, 0), 0.5, 1e-12);
    EXPECT_NEAR(s.sample(1.25, 7.5, 0), 0.0, 1e-12);
    // Rows: the first stored row is the top (v near 1).
    ImagePixels rows{1, 2, 2, {1.0f, 0.5f, 0.0f, 0.25f}};
    const ImageSampler r(rows);
    EXPECT_NEAR(r.sample(0.5, 0.75, 0), 1.0, 1e-12);
    EXPECT_NEAR(r.sample(0.5, 0.25, 0), 0.0, 1e-12);
    EXPECT_NEAR(r.sample(0.5, 0.25, 1), 0.25, 1e-12);
}

// An ImageLoader serving one in-memory image, to test the node without files.
class FakeImages : public ImageLoader {
public:
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override {
        if (path != "/images/h.png") return Diagnostic::error(ErrorCode::Image, "cannot read image '" + path + "'");
        return std::make_shared<const ImageSampler>(ImagePixels{2, 1, 2, {0.0f, 0.2f, 1.0f, 0.6f}});
    }
};

TEST(Nodes, ImageHeightNode) {
    Graph g;
    GraphBuilder b(g);
    const NodeId img = b.add("image_height");
    b.set(img, "path", ParamValue::makeString("h.png")).set(img, "tiling", ParamValue::makeVec2(2, 1));
    b.set(img, "channel", ParamValue::makeEnum(1));
    const NodeId out = b.add("output");
    b.link(img, "out", out, "displacement");
    FakeImages images;
    Diagnostics d;
    auto e = Evaluator::create(g, d, &images, "/images");
    ASSERT_TRUE(e.has_value());
    // u = 0.375 with tiling 2 → 0.75: the second texel's green channel, 0.6.
    EXPECT_NEAR(e->evaluate(at(0, 0, 0, 0.375, 0.5)).displacement, 0.6, 1e-6);
    // A missing image is an error naming the file and the node.
    Diagnostics missing;
    EXPECT_FALSE(Evaluator::create(g, missing, &images, "/elsewhere").has_value());
    ASSERT_TRUE(test::hasErrorContaining(missing, "/elsewhere/h.png"));
    EXPECT_EQ(missing.back().nodeId, img);
}

TEST(Nodes, OutputBaseColour) {
    Graph g;
    GraphBuilder b(g);
    const NodeId out = b.add("output");
    b.link(b.constant(0.5), "out", out, "displacement");
    EXPECT_EQ(test::evaluatorFor(g).evaluate(at(0, 0, 0)).baseColor, (std::array<double, 3>{0.8, 0.8, 0.8}));
    const NodeId c = b.add("color");
    b.set(c, "value", ParamValue::makeColor(0.1, 0.2, 0.3)).link(c, "out", out, "base_color");
    const MaterialSample s = test::evaluatorFor(g).evaluate(at(0, 0, 0));
    EXPECT_EQ(s.displacement, 0.5);
    EXPECT_EQ(s.baseColor, (std::array<double, 3>{0.1, 0.2, 0.3}));
}

// Definitions read their parameters and inputs through handles found by name (core/node_builders.h):
// a name the lists lack is refused while the library is built, never read as some other position.
TEST(Nodes, HandlesAreFoundByNameOrNotAtAll) {
    const NodeDef& remap = *findNodeDef("remap");
    EXPECT_EQ(node_builders::paramHandle(remap, "inMax").index, static_cast<std::size_t>(remap.paramIndex("inMax")));
    EXPECT_EQ(node_builders::inputHandle(remap, "x").index, static_cast<std::size_t>(remap.inputIndex("x")));
    EXPECT_THROW(node_builders::paramHandle(remap, "inmax"), std::logic_error);
    EXPECT_THROW(node_builders::inputHandle(remap, "y"), std::logic_error);
}

TEST(Nodes, EveryTypeIsCoveredAndWellFormed) {
    // If a node type is added, this list (and a hand-computed test above, or in its group's test file:
    // ramp_nodes_test.cpp) must grow with it.
    const std::set<std::string> tested{"abs", "add", "clamp", "color", "color_ramp", "combine", "float_curve", "constant", "constant_vec3", "divide",
                                       "fbm", "image_height", "max", "min", "mix", "multiply", "noise", "normal",
                                       "output", "parameter", "position", "pow", "remap", "ridged_multifractal", "sin", "reroute",
                                       "split", "stripes", "subtract", "transform", "turbulence", "uv",
                                       // tests/core/alu_nodes_test.cpp
                                       "smoothstep", "step", "fract", "floor", "modulo", "terrace", "map_range",
                                       "dot_product", "cross_product", "length", "distance", "normalize", "vector_scale",
                                       "vector_rotate", "checker", "bricks", "hex_tiles", "wave", "gradient_texture",
                                       "mix_color", "hsv",
                                       // tests/core/noise_basis_nodes_test.cpp
                                       "domain_warp", "fractal", "simplex", "simplex_2d", "value_noise", "value_noise_2d",
                                       "voronoi", "voronoi_2d"};
    std::set<std::string> library;
    for (const NodeDef& d : nodeLibrary()) {
        library.insert(d.type);
        EXPECT_FALSE(d.title.empty()) << d.type;
        EXPECT_FALSE(d.description.empty()) << d.type;
        EXPECT_TRUE(d.evaluate) << d.type;
        for (const ParamDef& p : d.params) {
            EXPECT_FALSE(p.description.empty()) << d.type << "." << p.name;
            EXPECT_LE(p.min, p.max) << d.type << "." << p.name;
        }
    }
    EXPECT_EQ(library, tested);
}

}  // namespace
}  // namespace relevo
