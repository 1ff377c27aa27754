// Forward-mode derivatives (Evaluator::evaluateJet, NodeDef::tangent) and the exact displaced normal
// (DisplacedSurface::normal): every node type's rule, the shipped presets and the normal on all four
// surfaces, each against central differences of the CPU values in double precision.
//
// Honest comparisons. A derivative is compared only where the central differences at two step sizes
// (h and h/2) agree, which they do not where a kink (abs, min, max, clamp, pow at 0, a texel centre of an
// image) lies within h of the point; each test asserts that the large majority of its samples were
// compared, so it cannot pass by skipping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/list_params.h"
#include "core/bounds.h"
#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/node_def.h"
#include "core/perlin.h"
#include "core/preset.h"
#include "core/ray_cast.h"
#include "core/surface.h"
#include "test_support.h"

namespace relevo {
namespace {

using Vec3 = std::array<double, 3>;

// [SECTION] Helpers

// Every image path reads the same small synthetic image (3 channels, non-square), so image_height runs
// without an image library.
class SyntheticImages : public ImageLoader {
public:
    Result<std::shared_ptr<const ImageSampler>> load(const std::string&) override {
        ImagePixels pixels{7, 5, 3, {}};
        std::mt19937 rng(99);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (int i = 0; i < pixels.width * pixels.height * pixels.channels; ++i) pixels.data.push_back(unit(rng));
        return std::make_shared<const ImageSampler>(std::move(pixels));
    }
};

Evaluator evaluatorWithImages(const Graph& graph) {
    SyntheticImages images;
    Diagnostics diagnostics;
    auto e = Evaluator::create(graph, diagnostics, &images);
    if (!e) {
        std::string all;
        for (const auto& d : diagnostics) all += formatDiagnostic(d) + "\n";
        ADD_FAILURE() << "graph does not evaluate:\n" << all;
        throw std::runtime_error("no evaluator");
    }
    return std::move(*e);
}

SurfacePoint moved(const SurfacePoint& p, const SurfaceTangent& t, double e) {
    SurfacePoint q = p;
    for (std::size_t i = 0; i < 3; ++i) q.position[i] += e * t.position[i];
    for (std::size_t i = 0; i < 2; ++i) q.uv[i] += e * t.uv[i];
    for (std::size_t i = 0; i < 3; ++i) q.normal[i] += e * t.normal[i];
    return q;
}

SurfaceTangent randomTangent(std::mt19937& rng) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    SurfaceTangent t;
    for (double& x : t.position) x = unit(rng);
    for (double& x : t.uv) x = unit(rng);
    for (double& x : t.normal) x = unit(rng);
    return t;
}

// Tallies of one test's comparisons.
struct Tally {
    int samples = 0;
    int compared = 0;
    int nonZero = 0;  // compared samples whose derivative is not 0
};

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

// Compares a derivative with central differences of f(ε) (the value moved ε along the tangent) at steps
// h and h/2; returns false (a kink nearby) when those two disagree.
template <typename F>
bool compareWithDifferences(double derivative, F&& f, Tally& tally, const std::string& what) {
    ++tally.samples;
    const double f0 = f(0.0);
    const double d1 = (f(kStep) - f(-kStep)) / (2 * kStep);
    const double d2 = (f(kStep / 2) - f(-kStep / 2)) / kStep;
    const double floor = 1e-3 * (1.0 + std::abs(f0));  // rounding of f, divided by the step, stays below it
    if (!std::isfinite(d1) || !std::isfinite(d2)) return false;
    if (std::abs(d1 - d2) > kTolerance * std::max({std::abs(d1), std::abs(d2), floor})) return false;
    const double richardson = (4 * d2 - d1) / 3;
    ++tally.compared;
    if (derivative != 0.0) ++tally.nonZero;
    EXPECT_LE(std::abs(derivative - richardson), kTolerance * std::max({std::abs(derivative), std::abs(richardson), floor}))
        << what << ": jet " << derivative << ", differences " << richardson << " (h: " << d1 << ", h/2: " << d2 << ")";
    return true;
}

// [SECTION] Every node type

// A parameter within its ParamDef range, narrowed where the range would make differences meaningless
// (frequencies up to 1000, 16 octaves) or the values huge.
ParamValue randomParam(const ParamDef& p, std::mt19937& rng) {
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    auto number = [&] {
        double lo = std::max(p.min, -3.0), hi = std::min(p.max, 3.0);
        if (p.name == "frequency") lo = 0.2, hi = 2.0;
        if (p.name == "lacunarity") lo = 1.2, hi = 2.2;
        return uniform(lo, hi);
    };
    switch (p.type) {
        case ParamType::Float: return ParamValue::makeFloat(number());
        case ParamType::Int:
            return ParamValue::makeInt(std::uniform_int_distribution<int>(int(p.min), std::min(int(p.max), 4))(rng));
        case ParamType::Enum: return ParamValue::makeEnum(std::uniform_int_distribution<int>(0, int(p.max))(rng));
        case ParamType::Vec2: return ParamValue::makeVec2(number(), number());
        case ParamType::Vec3: return ParamValue::makeVec3(number(), number(), number());
        case ParamType::Color: return ParamValue::makeColor(uniform(0, 1), uniform(0, 1), uniform(0, 1));
        case ParamType::String: return ParamValue::makeString(p.name == "path" ? "synthetic.png" : "name");
    }
    return p.defaultValue;
}

// A graph holding one node of the type under test, every input fed by a different smooth function of
// the surface point (a random scale-and-translate of the position, one of its components, the uv) or
// left to its fallback, and an output fed by a constant (the node itself is read by evaluateNodeJet).
struct NodeUnderTest {
    Graph graph;
    NodeId node = 0;
};

NodeUnderTest graphAround(const NodeDef& def, std::mt19937& rng) {
    NodeUnderTest t;
    GraphBuilder b(t.graph);
    auto coin = [&] { return std::bernoulli_distribution(0.5)(rng); };
    auto vec3Driver = [&] {
        const NodeId d = b.add("transform");
        b.set(d, "scale", randomParam(findNodeDef("transform")->params[0], rng));
        b.set(d, "translate", randomParam(findNodeDef("transform")->params[1], rng));
        return d;
    };
    auto floatDriver = [&]() -> std::pair<NodeId, std::string> {
        const NodeId s = b.add("split");
        b.link(vec3Driver(), "out", s, "v");
        return {s, std::array<const char*, 3>{"x", "y", "z"}[std::uniform_int_distribution<int>(0, 2)(rng)]};
    };
    t.node = b.add(def.type);
    for (const ParamDef& p : def.params) b.set(t.node, p.name, randomParam(p, rng));
    test::orderListParams(t.graph, t.node);
    if (def.type == "parameter") {  // min ≤ value ≤ max is required
        std::array<double, 3> v{};
        for (double& x : v) x = randomParam(def.params[1], rng).number[0];
        std::sort(v.begin(), v.end());
        b.set(t.node, "min", ParamValue::makeFloat(v[0])).set(t.node, "value", ParamValue::makeFloat(v[1]));
        b.set(t.node, "max", ParamValue::makeFloat(v[2]));
    }
    if (def.type == "clamp") {  // min > max clamps everything to max: no derivative left to test
        const double lo = t.graph.param(*t.graph.findNode(t.node), "min").number[0];
        const double hi = t.graph.param(*t.graph.findNode(t.node), "max").number[0];
        b.set(t.node, "min", ParamValue::makeFloat(std::min(lo, hi))).set(t.node, "max", ParamValue::makeFloat(std::max(lo, hi)));
    }
    for (const PinDef& pin : def.inputs) {
        // The first input is always linked, so that the node's own derivative is what moves; the others
        // are left to their fallbacks (inline values, the surface point) half of the time.
        if (pin.fallback != InputDefault::Required && &pin != &def.inputs.front() && coin()) continue;
        const bool asVec3 = pin.type == PinType::Vec3 || (pin.type == PinType::Generic && coin());
        if (pin.type == PinType::Vec2) {
            b.link(b.add("uv"), "out", t.node, pin.name);
        } else if (asVec3) {
            b.link(vec3Driver(), "out", t.node, pin.name);
        } else if (def.type == "color_ramp") {  // its stops lie in [0, 1]: a factor there, |sin|
            const auto [from, component] = floatDriver();
            const NodeId sine = b.add("sin"), magnitude = b.add("abs");
            b.link(from, component, sine, "x").link(sine, "out", magnitude, "x").link(magnitude, "out", t.node, pin.name);
        } else {
            const auto [from, component] = floatDriver();
            b.link(from, component, t.node, pin.name);
        }
    }
    b.link(b.constant(0.25), "out", b.add("output"), "displacement");
    return t;
}

bool outputsAreConstant(const std::string& type) {
    return type == "constant" || type == "constant_vec3" || type == "color" || type == "parameter";
}
// Piecewise-constant types: their derivative is 0 between the jumps (a jump within the step makes the
// differences at h and h/2 disagree, so those samples are skipped like kinks).
bool outputsArePiecewiseConstant(const std::string& type) { return type == "step" || type == "floor" || type == "checker"; }

TEST(Derivatives, EveryNodeTypeBringsItsDerivativeRule) {
    for (const NodeDef& def : nodeLibrary()) EXPECT_TRUE(bool(def.tangent)) << def.type << " has no NodeDef::tangent";
}

TEST(Derivatives, EveryNodeTypeMatchesCentralDifferences) {
    int typesTested = 0;
    for (const NodeDef& def : nodeLibrary()) {
        if (def.type == kOutputNodeType) continue;  // no outputs; evaluateJet reads through it (presets below)
        ++typesTested;
        std::mt19937 rng(std::hash<std::string>{}(def.type) & 0xffff);
        Tally tally;
        for (int g = 0; g < 25; ++g) {
            const NodeUnderTest t = graphAround(def, rng);
            const Evaluator e = evaluatorWithImages(t.graph);
            for (const SurfacePoint& p : test::randomPoints(4, 1.0, static_cast<unsigned>(rng()))) {
                const std::array<SurfaceTangent, 2> tangents{randomTangent(rng), randomTangent(rng)};
                const std::vector<ValueJet> jets = e.evaluateNodeJet(p, tangents, t.node);
                ASSERT_EQ(jets.size(), def.outputs.size()) << def.type;
                const std::vector<Value> values = e.evaluateNode(p, t.node);
                for (std::size_t o = 0; o < jets.size(); ++o) {
                    EXPECT_EQ(jets[o].value.type, values[o].type) << def.type;
                    for (int i = 0; i < dimension(values[o].type); ++i) {
                        EXPECT_EQ(jets[o].value[i], values[o][i]) << def.type << ": the jet's value is evaluate()'s";
                        for (std::size_t k = 0; k < tangents.size(); ++k) {
                            auto f = [&](double eps) { return e.evaluateNode(moved(p, tangents[k], eps), t.node)[o][i]; };
                            compareWithDifferences(jets[o].derivatives[k][i], f, tally,
                                                   def.type + " graph " + std::to_string(g) + " output " +
                                                       std::to_string(o) + "[" + std::to_string(i) + "]");
                        }
                    }
                }
            }
        }
        EXPECT_GE(tally.compared, tally.samples * 9 / 10) << def.type << ": too few samples away from kinks";
        if (!outputsAreConstant(def.type) && !outputsArePiecewiseConstant(def.type)) {
            EXPECT_GE(tally.nonZero, tally.samples / 10) << def.type << ": derivatives all 0";
        }
    }
    EXPECT_EQ(typesTested + 1, static_cast<int>(nodeLibrary().size()));
}

TEST(Derivatives, PerlinGradientIsTheDerivativeOfPerlinNoise) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> wide(-300.0, 300.0);
    Tally tally;
    for (int n = 0; n < 2000; ++n) {
        const Vec3 p{wide(rng), wide(rng), wide(rng)};
        const auto g = perlinNoiseGradient(p[0], p[1], p[2]);
        for (std::size_t axis = 0; axis < 3; ++axis) {
            auto f = [&](double e) {
                Vec3 q = p;
                q[axis] += e;
                return perlinNoise(q[0], q[1], q[2]);
            };
            compareWithDifferences(g[axis], f, tally, "perlinNoiseGradient axis " + std::to_string(axis));
        }
    }
    EXPECT_GE(tally.compared, tally.samples * 99 / 100);
}

TEST(Derivatives, KinksTakeTheDocumentedSide) {
    // abs at 0 → 0; min at a = b → a's; max at a = b → a's; pow at x ≤ 0 → 0.
    Graph g;
    GraphBuilder b(g);
    const NodeId split = b.add("split");  // x, y, z of the position
    const NodeId abs = b.add("abs"), mn = b.add("min"), mx = b.add("max"), pw = b.add("pow");
    b.link(split, "x", abs, "x").link(split, "x", mn, "a").link(split, "y", mn, "b");
    b.link(split, "x", mx, "a").link(split, "y", mx, "b").link(split, "x", pw, "x");
    b.link(b.add("position"), "out", split, "v");
    b.link(b.constant(0.0), "out", b.add("output"), "displacement");
    const Evaluator e = test::evaluatorFor(g);
    SurfacePoint p;
    p.position = {0.0, 0.0, 0.0};
    const auto tangents = partialTangents(false);
    auto d = [&](NodeId node, std::size_t k) { return e.evaluateNodeJet(p, tangents, node)[0].derivatives[k][0]; };
    EXPECT_EQ(d(abs, 0), 0.0);
    EXPECT_EQ(d(mn, 0), 1.0);
    EXPECT_EQ(d(mn, 1), 0.0);
    EXPECT_EQ(d(mx, 0), 1.0);
    EXPECT_EQ(d(mx, 1), 0.0);
    EXPECT_EQ(d(pw, 0), 0.0);
}

TEST(Derivatives, ImageDerivativeTakesTheCellAboveATexelCentre) {
    SyntheticImages images;
    const std::shared_ptr<const ImageSampler> image = *images.load("");
    const int w = image->pixels().width;
    // At a texel centre u = (i + ½)/w the blend's cell is [i, i + 1]: the slope is (texel i+1 − texel i)·w.
    const double u = (2 + 0.5) / w, v = (1 + 0.25) / image->pixels().height;
    const auto g = image->sampleGradient(u, v, 0);
    const double above = (image->sample(u + 1e-7, v, 0) - image->sample(u, v, 0)) / 1e-7;
    EXPECT_NEAR(g[0], above, 1e-6);
    EXPECT_EQ(image->sampleGradient(std::nan(""), v, 0)[0], 0.0);
}

// [SECTION] Presets

std::vector<std::filesystem::path> shippedPresets() {
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("materials")))
        if (entry.path().extension() == ".json") paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end());
    return paths;
}

Graph presetGraph(const std::filesystem::path& path) {
    PresetLoad load = loadPresetFile(path.string());
    EXPECT_TRUE(load.preset.has_value()) << path;
    return load.preset ? load.preset->graph : Graph{};
}

TEST(Derivatives, ShippedPresetsMatchCentralDifferences) {
    const auto presets = shippedPresets();
    ASSERT_GE(presets.size(), 8u);
    for (const auto& path : presets) {
        const Evaluator e = evaluatorWithImages(presetGraph(path));
        Tally tally;
        std::mt19937 rng(3);
        for (const SurfacePoint& p : test::randomPoints(150, 1.0, 77)) {
            std::vector<SurfaceTangent> tangents = partialTangents(true);
            tangents.push_back(randomTangent(rng));
            const MaterialJet jet = e.evaluateJet(p, tangents);
            ASSERT_EQ(jet.derivatives.size(), tangents.size());
            EXPECT_EQ(jet.displacement, e.evaluate(p).displacement);
            for (std::size_t k = 0; k < tangents.size(); ++k)
                compareWithDifferences(jet.derivatives[k], [&](double eps) { return e.evaluate(moved(p, tangents[k], eps)).displacement; },
                                       tally, path.filename().string() + " tangent " + std::to_string(k));
        }
        EXPECT_GE(tally.compared, tally.samples * 9 / 10) << path;
        EXPECT_GE(tally.nonZero, tally.samples / 4) << path;
    }
}

TEST(Derivatives, PartialTangentsAreTheCoordinateAxes) {
    const auto t = partialTangents(true);
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(partialTangents(false).size(), 3u);
    EXPECT_EQ(t[1].position, (Vec3{0, 1, 0}));
    EXPECT_EQ(t[4].uv, (std::array<double, 2>{0, 1}));
    EXPECT_EQ(t[3].normal, (Vec3{0, 0, 0}));
}

// [SECTION] The exact displaced normal

constexpr SurfaceKind kSurfaces[] = {SurfaceKind::Sphere, SurfaceKind::Cylinder, SurfaceKind::Torus, SurfaceKind::Plane};

double angle(const Vec3& a, const Vec3& b) {
    const Vec3 c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    return std::atan2(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// h = noise(2p)/5 + fbm(normal)/10 + image(uv)/10: reads the position, the normal and the uv.
Graph mixedGraph() {
    Graph g;
    GraphBuilder b(g);
    const NodeId noise = b.add("noise"), fbm = b.add("fbm"), image = b.add("image_height");
    b.set(noise, "frequency", ParamValue::makeFloat(2.0)).set(noise, "amplitude", ParamValue::makeFloat(0.2));
    b.set(fbm, "amplitude", ParamValue::makeFloat(0.1)).set(fbm, "octaves", ParamValue::makeInt(3));
    b.set(image, "path", ParamValue::makeString("synthetic.png"));
    b.set(image, "tiling", ParamValue::makeVec2(2.0, 1.0));
    b.link(b.add("normal"), "out", fbm, "p");
    const NodeId a = b.add("add"), c = b.add("add"), scaled = b.add("multiply");
    b.link(image, "out", scaled, "a").link(b.constant(0.1), "out", scaled, "b");
    b.link(noise, "out", a, "a").link(fbm, "out", a, "b").link(a, "out", c, "a").link(scaled, "out", c, "b");
    b.link(c, "out", b.add("output"), "displacement");
    return g;
}

struct Displaced {
    Evaluator evaluator;
    GraphBounds bounds;
    DisplacedSurface surface;
    Displaced(const Graph& graph, SurfaceKind kind, double heightScale)
        : evaluator(evaluatorWithImages(graph)),
          bounds(graphBounds(graph, evaluator.validated(), surfaceDomain(kind, {}))),
          surface(evaluator, kind, {}, heightScale, finiteOr(bounds), bounds.maxFrequency) {}
    // The normal does not depend on the bounds; an image's are unknown here (no image is passed to graphBounds).
    static std::array<double, 2> finiteOr(const GraphBounds& b) {
        if (std::isfinite(b.height.lo) && std::isfinite(b.height.hi)) return {b.height.lo, b.height.hi};
        return {-1.0, 1.0};
    }
};

// The exact normal against 4th-order differences of P at two steps (compared where those agree).
void checkNormals(const Graph& graph, SurfaceKind kind, const std::string& what) {
    const Displaced d(graph, kind, 0.7);
    ASSERT_TRUE(d.surface.usable());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0.02, 0.98);
    const double step = d.surface.defaultNormalStep();
    int samples = 0, compared = 0;
    for (int n = 0; n < 200; ++n) {
        const double u = unit(rng), v = unit(rng);
        const Vec3 exact = d.surface.normal(u, v);
        EXPECT_NEAR(norm(exact), 1.0, 1e-12);
        const Vec3 a = d.surface.differenceNormal(u, v, step), b = d.surface.differenceNormal(u, v, step / 2);
        ++samples;
        if (angle(a, b) > 1e-8) continue;  // a kink (the image's texel centres) within the stencil
        ++compared;
        EXPECT_LT(angle(exact, b), 1e-7) << what << " u " << u << " v " << v;
    }
    EXPECT_GE(compared, samples * 9 / 10) << what;
}

TEST(ExactNormal, MatchesDifferencesOnEverySurface) {
    const Graph lumpy = presetGraph(test::sourcePath("materials/lumpy.json"));
    const Graph mixed = mixedGraph();
    for (SurfaceKind kind : kSurfaces) {
        checkNormals(lumpy, kind, "lumpy on surface " + std::to_string(int(kind)));
        checkNormals(mixed, kind, "mixed on surface " + std::to_string(int(kind)));
    }
}

TEST(ExactNormal, IsFiniteAndUnitAtTheSpheresPoles) {
    const Displaced lumpy(presetGraph(test::sourcePath("materials/lumpy.json")), SurfaceKind::Sphere, 1.0);
    const Displaced mixed(mixedGraph(), SurfaceKind::Sphere, 1.0);
    for (double u : {0.0, 1e-12, 1e-9, 1e-7, 1e-6, 1.0 - 1e-6, 1.0 - 1e-9, 1.0}) {
        for (double v : {0.0, 0.3, 0.77}) {
            for (const Displaced* d : {&lumpy, &mixed}) {
                const Vec3 n = d->surface.normal(u, v);
                for (double c : n) EXPECT_TRUE(std::isfinite(c)) << "u " << u << " v " << v;
                EXPECT_NEAR(norm(n), 1.0, 1e-12) << "u " << u << " v " << v;
            }
            // A graph of the position alone is smooth through the pole: the exact normal is the
            // polar chart's difference normal there (a graph reading uv is genuinely singular).
            EXPECT_LT(angle(lumpy.surface.normal(u, v), lumpy.surface.differenceNormal(u, v)), 1e-7) << "u " << u << " v " << v;
        }
    }
    // The pole's normal does not depend on the v it is reached by.
    EXPECT_LT(angle(lumpy.surface.normal(0.0, 0.1), lumpy.surface.normal(0.0, 0.6)), 1e-12);
}

TEST(ExactNormal, AConstantDisplacementKeepsTheBaseNormal) {
    Graph g;
    GraphBuilder b(g);
    b.link(b.constant(0.1), "out", b.add("output"), "displacement");
    for (SurfaceKind kind : kSurfaces) {
        const Displaced d(g, kind, 1.0);
        const Vec3 n = d.surface.normal(0.3, 0.6), base = evaluateSurface(kind, 0.3, 0.6).normal;
        EXPECT_LT(angle(n, base), 1e-14) << int(kind);
    }
}

TEST(ExactNormal, UnitFrameIsOrthonormalAndMatchesTheSurfaceDerivatives) {
    for (SurfaceKind kind : kSurfaces) {
        for (double u : {0.13, 0.5, 0.81}) {
            const SurfaceFrame f = evaluateSurface(kind, u, 0.37);
            const SurfaceUnitFrame t = evaluateUnitFrame(kind, u, 0.37);
            const auto metric = surfaceMetric(kind, u, 0.37);
            for (std::size_t i = 0; i < 3; ++i) {
                EXPECT_NEAR(t.tangent[i], f.du[i] / metric[0], 1e-14);
                EXPECT_NEAR(t.bitangent[i], f.dv[i] / metric[1], 1e-14);
                EXPECT_NEAR(t.normalDt[i], f.normalDu[i] / metric[0], 1e-14);
                EXPECT_NEAR(t.normalDb[i], f.normalDv[i] / metric[1], 1e-14);
            }
            const Vec3 c{t.tangent[1] * t.bitangent[2] - t.tangent[2] * t.bitangent[1],
                         t.tangent[2] * t.bitangent[0] - t.tangent[0] * t.bitangent[2],
                         t.tangent[0] * t.bitangent[1] - t.tangent[1] * t.bitangent[0]};
            EXPECT_LT(angle(c, t.normal), 1e-14);
        }
    }
}

}  // namespace
}  // namespace relevo
