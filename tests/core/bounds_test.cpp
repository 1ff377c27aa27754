// Interval analysis of graphs (core/bounds.h): every CPU evaluation over a surface lies within the
// bounds — for every shipped preset on each of the four surfaces, and for every node type with random
// parameters and inputs — and for the shipped presets the bounds are at most 4× the sampled range.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <thread>

#include "tests/support/list_params.h"
#include "core/bounds.h"
#include "core/eval.h"
#include "core/graph_builder.h"
#include "core/image.h"
#include "core/noise_bounds.h"
#include "core/preset.h"
#include "core/surface.h"
#include "core/validate.h"
#include "test_support.h"

namespace relevo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Sanitized builds (CI's ASan + UBSan run) evaluate a tenth of the points: the checks are the same,
// at several times the cost per evaluation.
#if defined(__SANITIZE_ADDRESS__)
constexpr long kSanitizedDivisor = 10;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr long kSanitizedDivisor = 10;
#else
constexpr long kSanitizedDivisor = 1;
#endif
#else
constexpr long kSanitizedDivisor = 1;
#endif
constexpr SurfaceKind kSurfaces[] = {SurfaceKind::Sphere, SurfaceKind::Cylinder, SurfaceKind::Torus, SurfaceKind::Plane};

// [SECTION] Helpers
SurfacePoint surfacePoint(SurfaceKind kind, double u, double v, const SurfaceShape& shape = {}) {
    const SurfaceFrame f = evaluateSurface(kind, u, v, shape);
    SurfacePoint p;
    p.position = f.position;
    p.uv = {u, v};
    p.normal = f.normal;
    return p;
}

// Deterministic random (u, v) in [0, 1]², every 64th on an edge or corner of the domain.
std::array<double, 2> randomUv(std::mt19937_64& rng, long i) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double u = unit(rng), v = unit(rng);
    if (i % 64 == 0) u = double(i / 64 % 2);
    if (i % 128 == 0) v = double(i / 128 % 2);
    return {u, v};
}

// Runs job(i) for i in [0, count) on every core; the jobs write only their own results.
template <typename Job>
void parallelFor(int count, Job job) {
    std::atomic<int> next{0};
    const unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 16u));
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            for (int i = next++; i < count; i = next++) job(i);
        });
    for (std::thread& t : pool) t.join();
}

// What the evaluations over a domain gave, against the bounds.
struct Sampled {
    double lo = kInf, hi = -kInf;  // over the finite values
    long points = 0;
    long outside = 0;
    std::string firstOutside;
    // where() names the point, for the first failure only (building the text costs more than evaluating).
    template <typename Where>
    void add(double x, const Interval& bound, Where where) {
        ++points;
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
        if (bound.admits(x)) return;
        if (outside++ == 0) {
            std::ostringstream s;
            s << std::setprecision(17) << x << " outside [" << bound.lo << ", " << bound.hi << "] " << where();
            firstOutside = s.str();
        }
    }
    double width() const { return hi >= lo ? hi - lo : 0.0; }
};

std::string text(const Interval& i) {
    std::ostringstream s;
    s << std::setprecision(6) << "[" << i.lo << ", " << i.hi << "]";
    return s.str();
}

// An in-memory ImageLoader.
class FakeImages : public ImageLoader {
public:
    void add(const std::string& path, ImagePixels pixels) {
        images_[path] = std::make_shared<const ImageSampler>(std::move(pixels));
    }
    Result<std::shared_ptr<const ImageSampler>> load(const std::string& path) override {
        auto it = images_.find(path);
        if (it != images_.end()) return it->second;
        return Diagnostic::error(ErrorCode::Image, "cannot read image '" + path + "': no such file");
    }

private:
    std::map<std::string, std::shared_ptr<const ImageSampler>> images_;
};

ImagePixels randomImage(int width, int height, int channels, double lo, double hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(static_cast<float>(lo), static_cast<float>(hi));
    ImagePixels p{width, height, channels, {}};
    for (int i = 0; i < width * height * channels; ++i) p.data.push_back(value(rng));
    return p;
}

// The images the node-type graphs read: grey, two-channel (b and a read its second) and HDR-like.
constexpr const char* kImageDir = "/fake";
const char* const kImagePaths[] = {"grey.png", "two.png", "hdr.exr"};
void addImages(FakeImages& images) {
    images.add(resolvePath(kImageDir, kImagePaths[0]), randomImage(9, 7, 1, 0.2, 0.7, 1));
    images.add(resolvePath(kImageDir, kImagePaths[1]), randomImage(5, 3, 2, 0.0, 1.0, 2));
    images.add(resolvePath(kImageDir, kImagePaths[2]), randomImage(4, 6, 4, -3.0, 5.0, 3));
}

std::vector<std::filesystem::path> shippedPresets() {
    std::vector<std::filesystem::path> presets;
    for (const char* folder : {"materials", "materials/bench"})
        for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath(folder)))
            if (entry.path().extension() == ".json") presets.push_back(entry.path());
    std::sort(presets.begin(), presets.end());
    return presets;
}

// [SECTION] Intervals
TEST(BoundsInterval, DivisionByAnIntervalHoldingZeroIsEntire) {
    const Interval one{1, 2}, zeroed{-1, 1}, zero{0, 0};
    EXPECT_EQ(one / zeroed, Interval::entire());
    EXPECT_EQ(zero / zeroed, Interval::entire());  // 0 / 0 is NaN
    EXPECT_EQ(one / Interval({0, 1}), Interval::entire());
    EXPECT_EQ(one / Interval({-0.0, 1}), Interval::entire());  // 1 / −0 is −inf
    EXPECT_EQ(one / Interval({2, 4}), Interval({0.25, 1}));
    EXPECT_EQ(Interval({-1, 3}) / Interval({-2, -1}), Interval({-3, 1}));
    // Overflow gives an infinite end, never NaN.
    const Interval huge = Interval{1, 1e300} * Interval{1, 1e300};
    EXPECT_EQ(huge.hi, kInf);
    EXPECT_FALSE(std::isnan(huge.lo));
    EXPECT_EQ(huge - huge, Interval::entire());
}

TEST(BoundsInterval, UnboundedInputsGiveEntire) {
    const Interval e = Interval::entire(), x{0, 1};
    for (const Interval& r : {e + x, x * e, interval::min(x, e), interval::max(e, x), interval::abs(e), interval::sin(e),
                              interval::clamp(e, 0, 1), interval::powPositivePart(e, 2), interval::mix(x, x, e)})
        EXPECT_EQ(r, Interval::entire());
    EXPECT_TRUE(e.admits(std::nan("")));
    EXPECT_FALSE(x.admits(std::nan("")));
    EXPECT_EQ(Interval::point(kInf), Interval::entire());
}

TEST(BoundsInterval, SineNarrowsToItsExactRange) {
    const double pi = std::numbers::pi;
    const Interval a = interval::sin({0.1, 0.2});
    EXPECT_LE(a.lo, std::sin(0.1));
    EXPECT_GE(a.hi, std::sin(0.2));
    EXPECT_NEAR(a.lo, std::sin(0.1), 1e-15);
    EXPECT_NEAR(a.hi, std::sin(0.2), 1e-15);
    EXPECT_EQ(interval::sin({1.0, 2.0}).hi, 1.0);  // holds π/2
    EXPECT_NEAR(interval::sin({1.0, 2.0}).lo, std::sin(1.0), 1e-15);
    EXPECT_EQ(interval::sin({4.0, 5.0}).lo, -1.0);  // holds 3π/2
    EXPECT_EQ(interval::sin({0.0, 2 * pi}), (Interval{-1, 1}));
    EXPECT_EQ(interval::sin({1e13, 1e13 + 1}), (Interval{-1, 1}));
    // Far from the origin too: 1000π/2 + ½ ± 0.1 holds no extremum (1000π/2 is a multiple of π).
    const double c = 1000 * pi / 2 + 0.5;
    const Interval far = interval::sin({c - 0.1, c + 0.1});
    EXPECT_GT(far.lo, 0.3);
    EXPECT_LT(far.hi, 0.6);
    // Dense check: every sample inside its interval's bound.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> centre(-1e4, 1e4), halfWidth(0.0, 4.0), unit(0.0, 1.0);
    for (int i = 0; i < 20000; ++i) {
        const double m = centre(rng), h = halfWidth(rng) * unit(rng) * unit(rng);
        const Interval r = interval::sin({m - h, m + h});
        for (double t : {m - h, m + h, m + h * (2 * unit(rng) - 1)}) ASSERT_TRUE(r.admits(std::sin(t))) << t;
    }
}

TEST(BoundsInterval, MixRemapPowAndClamp) {
    // mix over t in [0, 1] stays between its ends (up to rounding), unlike the naive a(1−t) + bt.
    const Interval m = interval::mix({0, 1}, {0, 1}, {0, 1});
    EXPECT_LE(m.hi, 1 + 1e-15);
    EXPECT_GE(m.lo, -1e-15);
    EXPECT_EQ(interval::mix({0, 1}, {0, 1}, {-1, 1}), (Interval{-1, 3}));
    EXPECT_EQ(interval::remap({0, 1}, 2, 2, 0, 1), Interval::entire());  // inMax = inMin: inf or NaN
    const Interval r = interval::remap({0, 0.12}, 0, 0.12, 0, 1);
    EXPECT_NEAR(r.lo, 0, 1e-15);
    EXPECT_NEAR(r.hi, 1, 1e-15);
    const Interval p = interval::powPositivePart({-2, 4}, 0.5);
    EXPECT_EQ(p.lo, 0.0);
    EXPECT_GE(p.hi, 2.0);
    EXPECT_NEAR(p.hi, 2.0, 1e-15);
    EXPECT_EQ(interval::clamp({-5, 0.5}, 0, 1), (Interval{0, 0.5}));
    EXPECT_EQ(interval::clamp({-5, 5}, 2, 1), (Interval{1, 1}));  // min > max: always max
    EXPECT_EQ(interval::square({-3, 2}), (Interval{0, 9}));
}

// [SECTION] Node library and domains
TEST(Bounds, EveryNodeTypeHasARule) {
    for (const NodeDef& d : nodeLibrary()) EXPECT_TRUE(static_cast<bool>(d.bounds)) << d.type;
}

TEST(Bounds, ImageBoundsRepeatTheLastChannel) {
    ImagePixels p{2, 1, 2, {0.25f, 0.5f, 0.75f, 0.125f}};
    const ImageBounds b = imageBounds(p);
    EXPECT_EQ(b.channels[0], (Interval{0.25, 0.75}));
    EXPECT_EQ(b.channels[1], (Interval{0.125, 0.5}));
    EXPECT_EQ(b.channels[2], b.channels[1]);
    EXPECT_EQ(b.channels[3], b.channels[1]);
    EXPECT_EQ(imageBounds(ImagePixels{}).channels[0], (Interval{0, 0}));  // an empty image samples as 0
    p.data[1] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(imageBounds(p).channels[1], Interval::entire());
}

TEST(Bounds, SurfaceDomainsHoldEverySurfacePointAndBoundItsRates) {
    std::mt19937_64 rng(11);
    const SurfaceShape shapes[] = {SurfaceShape{}, SurfaceShape{0.4, 3.0, 2.0, 0.5, 5.0}};
    for (const SurfaceShape& shape : shapes)
        for (SurfaceKind kind : kSurfaces) {
            const BoundsDomain d = surfaceDomain(kind, shape);
            for (long i = 0; i < 20000; ++i) {
                const auto [u, v] = randomUv(rng, i);
                const SurfacePoint p = surfacePoint(kind, u, v, shape);
                for (std::size_t k = 0; k < 3; ++k) {
                    ASSERT_TRUE(d.position[k].admits(p.position[k])) << surfaceName(kind) << " " << u << " " << v;
                    ASSERT_TRUE(d.normal[k].admits(p.normal[k])) << surfaceName(kind);
                }
                for (std::size_t k = 0; k < 2; ++k) ASSERT_TRUE(d.uv[k].admits(p.uv[k]));
                // Slopes between close points: |Δuv| and |ΔN| against the rates times |Δx|.
                const double h = 1e-5, du = u < 0.5 ? h : -h, dv = v < 0.5 ? h : -h;
                const SurfacePoint q = surfacePoint(kind, u + du, v + dv, shape);
                double dx = 0, dn = 0;
                for (std::size_t k = 0; k < 3; ++k) {
                    dx += (q.position[k] - p.position[k]) * (q.position[k] - p.position[k]);
                    dn += (q.normal[k] - p.normal[k]) * (q.normal[k] - p.normal[k]);
                }
                if (dx == 0) continue;
                EXPECT_LE(std::hypot(du, dv), d.uvRate * std::sqrt(dx) * (1 + 1e-3)) << surfaceName(kind);
                EXPECT_LE(std::sqrt(dn), d.normalRate * std::sqrt(dx) * (1 + 1e-3) + 1e-12) << surfaceName(kind);
            }
        }
    EXPECT_EQ(surfaceDomain(SurfaceKind::Sphere, {}).uvRate, kInf);  // the poles
}

TEST(Bounds, MissingImagesAreReportedAndUnbounded) {
    Graph g;
    GraphBuilder b(g);
    const NodeId image = b.add("image_height");
    b.set(image, "path", ParamValue::makeString("nowhere.png"));
    b.link(image, "out", b.add("output"), "displacement");
    FakeImages images;
    const GraphBounds r = graphBounds(g, validate(g), surfaceDomain(SurfaceKind::Plane, {}), &images, "/presets");
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].nodeId, image);
    EXPECT_NE(r.diagnostics[0].message.find("/presets/nowhere.png"), std::string::npos);
    EXPECT_EQ(r.height, Interval::entire());
}

TEST(Bounds, ThesisLumpyIsTheNoiseBoundTimesItsAmplitude) {
    const Graph g = thesisLumpy();
    const GraphBounds r = graphBounds(g, validate(g), surfaceDomain(SurfaceKind::Sphere, {}));
    const double amplitude = g.param(*g.findNode(1), "amplitude").number[0];
    EXPECT_EQ(r.height, (Interval{-std::abs(amplitude) * kPerlinNoiseBound, std::abs(amplitude) * kPerlinNoiseBound}));
    const double frequency = g.param(*g.findNode(1), "frequency").number[0];
    EXPECT_DOUBLE_EQ(r.maxFrequency, frequency);  // noise(f · position): f cycles per unit
    EXPECT_DOUBLE_EQ(r.rate, std::abs(amplitude) * frequency * kPerlinGradientBound);
}

// [SECTION] Shipped presets
// 10⁶ points per preset (a quarter on each surface). The bound's width may be at most 4× the
// sampled range on every surface (a constant height must be bounded exactly).
constexpr long kPresetPoints = 1'000'000 / kSanitizedDivisor;
constexpr double kTightness = 4.0;

struct PresetRun {
    std::string name;
    SurfaceKind kind;
    GraphBounds bounds;
    Sampled height;
    double steepest = 0;  // largest |Δh| / |Δx| between close points
    std::string error;
};

TEST(Bounds, ShippedPresetsHoldEveryEvaluationAndAreTight) {
    const auto presets = shippedPresets();
    ASSERT_GE(presets.size(), 14u);
    std::vector<PresetRun> runs(presets.size() * 4);
    const auto start = std::chrono::steady_clock::now();
    parallelFor(static_cast<int>(runs.size()), [&](int job) {
        PresetRun& run = runs[static_cast<std::size_t>(job)];
        const auto& path = presets[static_cast<std::size_t>(job / 4)];
        run.name = path.parent_path().filename().string() + "/" + path.filename().string();
        run.kind = kSurfaces[job % 4];
        const PresetLoad load = loadPresetFile(path.string());
        Diagnostics diagnostics;
        auto evaluator = load.preset ? Evaluator::create(load.preset->graph, diagnostics) : std::nullopt;
        if (!evaluator) {
            run.error = "does not evaluate";
            return;
        }
        run.bounds = graphBounds(load.preset->graph, evaluator->validated(), surfaceDomain(run.kind, {}));
        std::mt19937_64 rng(static_cast<unsigned>(job) * 7919u + 1u);
        for (long i = 0; i < kPresetPoints / 4; ++i) {
            const std::array<double, 2> uv = randomUv(rng, i);
            const double u = uv[0], v = uv[1];  // not a structured binding: clang before 16 cannot capture those
            const SurfacePoint p = surfacePoint(run.kind, u, v);
            const double h = evaluator->evaluate(p).displacement;
            run.height.add(h, run.bounds.height, [&] { return "at uv " + std::to_string(u) + ", " + std::to_string(v); });
            if (i % 16 == 0) {
                // The rate bounds slopes along the surface (chord ≤ arc, so this is a weaker check).
                const SurfacePoint q = surfacePoint(run.kind, std::clamp(u + 1e-6, 0.0, 1.0), std::clamp(v - 1e-6, 0.0, 1.0));
                const double dx = std::hypot(q.position[0] - p.position[0], q.position[1] - p.position[1], q.position[2] - p.position[2]);
                if (dx > 1e-9) run.steepest = std::max(run.steepest, std::abs(evaluator->evaluate(q).displacement - h) / dx);
            }
        }
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream table;
    table << std::setprecision(4) << "preset surface: bound | sampled | width ratio | frequency | rate ≥ slope\n";
    for (const PresetRun& run : runs) {
        SCOPED_TRACE(run.name + " on the " + std::string(surfaceName(run.kind)));
        ASSERT_TRUE(run.error.empty()) << run.error;
        EXPECT_EQ(run.height.outside, 0) << run.height.firstOutside;
        EXPECT_TRUE(run.bounds.height.bounded());
        EXPECT_LE(run.bounds.height.width(), kTightness * run.height.width())
            << text(run.bounds.height) << " vs sampled [" << run.height.lo << ", " << run.height.hi << "]";
        EXPECT_LE(run.steepest, run.bounds.rate * (1 + 1e-6) + 1e-9);
        const double ratio = run.height.width() > 0 ? run.bounds.height.width() / run.height.width() : 0.0;
        table << run.name << " " << surfaceName(run.kind) << ": " << text(run.bounds.height) << " | [" << run.height.lo << ", "
              << run.height.hi << "] | " << ratio << " | " << run.bounds.maxFrequency << " | " << run.bounds.rate << " ≥ "
              << run.steepest << "\n";
    }
    std::cout << table.str() << runs.size() / 4 << " presets, " << kPresetPoints << " points each, " << seconds << " s\n";
}

// [SECTION] Every node type, with random parameters and inputs
// 400 random graphs of 2500 points each per node type (10⁶ points; many graphs matter more than
// many points per graph): the node under test ("subject") fed
// by random sources (surface inputs, constants, noises, transforms), its outputs checked at every point.
//
// The 4× tightness is not asked of single nodes with random inputs. Medians are 1 to 2, but the worst
// of 400 graphs (the table this test prints) exceeds 4 for:
//   divide     a denominator near 0 gives a huge quotient range (holding 0: entire(), not counted)
//   mix, multiply, add, subtract, min, max, abs, combine  intervals lose the correlation between inputs
//              (x − x, x · x, a source feeding two pins: the dependency problem), up to 10⁶ for mix
//   noise, fbm, ridged_multifractal  over a small argument box the bound is the value at its centre
//              ± G · radius with G = 6.59 the worst-case slope, a few times the sampled one; over a large
//              box a few octaves' samples stay well inside the global bound; octaves add as if independent
//   pow        exponents up to 64 magnify the gap at the top of the base's range (ratios beyond 10⁹⁰)
// image_height can too in principle (a small uv box reads a few texels; the bound is the channel's range).
constexpr int kTrials = 400;
constexpr long kPointsPerTrial = 2'500 / kSanitizedDivisor;

class RandomGraph {
public:
    RandomGraph(std::mt19937_64& rng) : rng_(rng), b_(g_) {}

    Graph& graph() { return g_; }
    GraphBuilder& builder() { return b_; }

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

    // A number for a parameter: anywhere in its range, near zero, or an end.
    double number(double lo, double hi) {
        const int kind = pick(10);
        if (kind < 4) return uniform(lo, hi);
        if (kind < 9) return uniform(std::max(lo, -4.0), std::min(hi, 4.0));
        return pick(2) ? lo : hi;
    }

    void randomParams(NodeId id, const NodeDef& def) {
        // Drawn again (a few times) while the draw breaks one of the type's cross-parameter rules
        // (NodeDef::checkParams: smoothstep's edge0 = edge1 when both land on an end of the range).
        for (int attempt = 0; attempt < 8; ++attempt) {
            drawParams(id, def);
            if (!def.checkParams) return;
            std::vector<ParamValue> values;
            for (const ParamDef& p : def.params) values.push_back(g_.param(*g_.findNode(id), p.name));
            std::vector<std::string> problems;
            def.checkParams(values, problems);
            if (problems.empty()) return;
        }
    }
    void drawParams(NodeId id, const NodeDef& def) {
        for (const ParamDef& p : def.params) {
            ParamValue v = p.defaultValue;
            switch (p.type) {
                case ParamType::Float: v.number[0] = number(p.min, p.max); break;
                case ParamType::Int: v.number[0] = std::round(uniform(p.min, p.max)); break;
                case ParamType::Enum: v.number[0] = double(pick(static_cast<int>(p.enumNames.size()))); break;
                case ParamType::Vec2:
                case ParamType::Vec3:
                    for (int i = 0; i < componentCount(p.type); ++i) v.number[static_cast<std::size_t>(i)] = number(p.min, p.max);
                    break;
                case ParamType::Color:
                    for (double& x : v.number) x = uniform(0, 1);
                    break;
                case ParamType::String: v.text = p.name == "path" ? kImagePaths[pick(3)] : "p"; break;
            }
            b_.set(id, p.name, v);
        }
        if (def.type == "remap" && g_.param(*g_.findNode(id), "inMin") == g_.param(*g_.findNode(id), "inMax")) {
            const double inMin = g_.param(*g_.findNode(id), "inMin").number[0];  // within [−1e6, 1e6]
            b_.set(id, "inMax", ParamValue::makeFloat(inMin < 0 ? inMin + 1 : inMin - 1));
        }
        if (def.type == "parameter") {
            const double lo = number(-1e3, 1e3), hi = lo + std::abs(number(0, 1e3));
            b_.set(id, "min", ParamValue::makeFloat(lo)).set(id, "max", ParamValue::makeFloat(hi));
            b_.set(id, "value", ParamValue::makeFloat(uniform(lo, hi)));
        }
    }

    NodeId randomNode(const std::string& type) {
        const NodeId id = b_.add(type);
        randomParams(id, *findNodeDef(type));
        test::orderListParams(g_, id);
        return id;
    }

    // A random source of a concrete type; depth limits nesting.
    PinRef source(PinType type, int depth = 0) {
        if (type == PinType::Vec2) return {b_.add("uv"), "out"};
        if (type == PinType::Vec3) {
            switch (pick(depth > 0 ? 3 : 5)) {
                case 0: return {b_.add("position"), "out"};
                case 1: return {b_.add("normal"), "out"};
                case 2: return {randomNode("constant_vec3"), "out"};
                case 3: {
                    const NodeId t = randomNode("transform");
                    if (pick(2)) b_.link(b_.add("normal"), "out", t, "p");
                    return {t, "out"};
                }
                default: {
                    const NodeId c = b_.add("combine");
                    for (const char* pin : {"x", "y", "z"}) {
                        const PinRef s = source(PinType::Float, depth + 1);
                        b_.link(s.node, s.pin, c, pin);
                    }
                    return {c, "out"};
                }
            }
        }
        switch (pick(depth > 0 ? 4 : 8)) {
            case 0: return {randomNode("constant"), "out"};
            case 1: return {randomNode("parameter"), "out"};
            case 2:
            case 3: {
                const NodeId s = b_.add("split");
                b_.link(pick(3) ? b_.add("position") : b_.add("normal"), "out", s, "v");
                return {s, std::string(1, "xyz"[pick(3)])};
            }
            case 7: {
                // A quotient: unbounded (inf, NaN) where the denominator reaches 0, as on the plane's z.
                const NodeId d = b_.add("divide");
                const PinRef a = source(PinType::Float, depth + 1), q = source(PinType::Float, depth + 1);
                b_.link(a.node, a.pin, d, "a").link(q.node, q.pin, d, "b");
                return {d, "out"};
            }
            default: {
                static const char* const noises[] = {"noise", "fbm", "turbulence", "ridged_multifractal"};
                const NodeId n = randomNode(noises[pick(4)]);
                const PinRef p = source(PinType::Vec3, depth + 1);
                b_.link(p.node, p.pin, n, "p");
                return {n, "out"};
            }
        }
    }

    // A random graph of `count` math and vector nodes over random sources, each reading earlier
    // values; returns a float value to displace by.
    PinRef randomNetwork(int count) {
        std::vector<PinRef> pools[3] = {{source(PinType::Float), source(PinType::Float)}, {source(PinType::Vec2)},
                                        {source(PinType::Vec3), source(PinType::Vec3)}};
        static const char* const types[] = {"add", "subtract", "multiply", "divide", "min", "max", "mix", "clamp",
                                            "abs", "pow", "sin", "remap", "split", "combine", "transform", "stripes",
                                            "noise", "fbm", "turbulence", "ridged_multifractal", "image_height"};
        auto any = [&](int dim) { return pools[dim - 1][static_cast<std::size_t>(pick(static_cast<int>(pools[dim - 1].size())))]; };
        for (int k = 0; k < count; ++k) {
            const NodeDef& def = *findNodeDef(types[pick(static_cast<int>(std::size(types)))]);
            const NodeId id = randomNode(def.type);
            const int dim = 1 + pick(3);
            bool first = true;
            for (const PinDef& pin : def.inputs) {
                const int want = pin.type == PinType::Generic ? (first || pick(2) ? dim : 1) : dimension(pin.type);
                first = first && pin.type != PinType::Generic;
                const PinRef from = any(want);
                b_.link(from.node, from.pin, id, pin.name);
            }
            for (const PinDef& out : def.outputs)
                pools[(out.type == PinType::Generic ? dim : dimension(out.type)) - 1].push_back({id, out.name});
        }
        return pools[0].back();
    }

private:
    std::mt19937_64& rng_;
    Graph g_;
    GraphBuilder b_;
};

struct NodeTypeRun {
    Sampled outputs;  // every output component of the subject
    Sampled height;
    double ratio = -1;  // bound width / sampled width of the first output's first component, when finite
    std::string error;
};

TEST(Bounds, EveryNodeTypeHoldsEveryEvaluation) {
    const auto& library = nodeLibrary();
    const int jobs = static_cast<int>(library.size()) * kTrials;
    std::vector<NodeTypeRun> runs(static_cast<std::size_t>(jobs));
    FakeImages images;
    addImages(images);
    const auto start = std::chrono::steady_clock::now();
    parallelFor(jobs, [&](int job) {
        const NodeDef& def = library[static_cast<std::size_t>(job / kTrials)];
        NodeTypeRun& run = runs[static_cast<std::size_t>(job)];
        std::mt19937_64 rng(static_cast<unsigned>(job) * 104729u + 17u);
        RandomGraph r(rng);
        GraphBuilder& b = r.builder();
        const NodeId output = b.add(std::string(kOutputNodeType));
        NodeId subject = output;
        if (def.type != kOutputNodeType) {
            subject = r.randomNode(def.type);
            const int dim = 1 + r.pick(3);
            bool firstGeneric = true;
            for (const PinDef& pin : def.inputs) {
                PinType type = pin.type;
                if (type == PinType::Generic) {
                    type = firstGeneric || r.pick(2) ? vectorType(dim) : PinType::Float;
                    firstGeneric = false;
                } else if (pin.fallback != InputDefault::Required && r.pick(3) == 0) {
                    continue;  // the fallback
                }
                const PinRef s = r.source(type);
                b.link(s.node, s.pin, subject, pin.name);
            }
        }
        // The displacement: the subject's float output, the x of its vec3 output, else a random float.
        const auto& outs = def.outputs;
        PinType firstType = PinType::Float;
        if (!outs.empty()) {
            Graph probe = r.graph();
            GraphBuilder p(probe);
            p.link(p.constant(0), "out", output, "displacement");
            const ValidatedGraph v = validate(probe);
            if (!v.ok) {
                run.error = "random graph does not validate: " + (v.diagnostics.empty() ? "" : v.diagnostics[0].message);
                return;
            }
            firstType = v.pinType(*probe.findNode(subject), outs[0]);
        }
        if (outs.empty() || firstType == PinType::Vec2) {
            const PinRef s = r.source(PinType::Float);
            b.link(s.node, s.pin, output, "displacement");
        } else if (firstType == PinType::Vec3) {
            const NodeId split = b.add("split");
            b.link(subject, outs[0].name, split, "v").link(split, "x", output, "displacement");
        } else {
            b.link(subject, outs[0].name, output, "displacement");
        }

        Diagnostics diagnostics;
        auto evaluator = Evaluator::create(r.graph(), diagnostics, &images, kImageDir);
        if (!evaluator) {
            run.error = "does not evaluate: " + (diagnostics.empty() ? "" : formatDiagnostic(diagnostics[0]));
            return;
        }
        SurfaceShape shape;
        if (r.pick(3) == 0) shape = {r.uniform(0.2, 3), r.uniform(0.2, 4), r.uniform(1.5, 3), r.uniform(0.1, 1.4), r.uniform(0.5, 8)};
        const SurfaceKind kind = kSurfaces[r.pick(4)];
        const GraphBounds bounds = graphBounds(r.graph(), evaluator->validated(), surfaceDomain(kind, shape), &images, kImageDir);
        const std::vector<ValueBounds>& subjectBounds = bounds.nodes.at(subject);
        Sampled first;
        for (long i = 0; i < kPointsPerTrial; ++i) {
            const std::array<double, 2> uv = randomUv(rng, i);
            const double u = uv[0], v = uv[1];  // not a structured binding: clang before 16 cannot capture those
            const SurfacePoint p = surfacePoint(kind, u, v, shape);
            const std::vector<Value> values = evaluator->evaluateNode(p, subject);
            for (std::size_t o = 0; o < values.size(); ++o)
                for (int c = 0; c < dimension(values[o].type); ++c) {
                    run.outputs.add(values[o][c], subjectBounds[o][c], [&] {
                        return def.outputs[o].name + "[" + std::to_string(c) + "] at uv " + std::to_string(u) + ", " +
                               std::to_string(v) + " of the " + std::string(surfaceName(kind));
                    });
                    if (o == 0 && c == 0) first.add(values[o][c], subjectBounds[o][c], [] { return std::string(); });
                }
            if (i % 4 == 0) run.height.add(evaluator->evaluate(p).displacement, bounds.height, [] { return std::string("height"); });
        }
        if (!subjectBounds.empty() && subjectBounds[0][0].bounded() && first.width() > 0)
            run.ratio = subjectBounds[0][0].width() / first.width();
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ostringstream table;
    table << std::setprecision(3) << "node type: median | worst width ratio (over " << kTrials << " random graphs)\n";
    for (std::size_t t = 0; t < library.size(); ++t) {
        SCOPED_TRACE(library[t].type);
        std::vector<double> ratios;
        for (int k = 0; k < kTrials; ++k) {
            const NodeTypeRun& run = runs[t * kTrials + static_cast<std::size_t>(k)];
            ASSERT_TRUE(run.error.empty()) << run.error;
            EXPECT_EQ(run.outputs.outside, 0) << run.outputs.firstOutside;
            EXPECT_EQ(run.height.outside, 0) << run.height.firstOutside;
            if (run.ratio >= 0) ratios.push_back(run.ratio);
        }
        std::sort(ratios.begin(), ratios.end());
        table << library[t].type << ": ";
        if (ratios.empty()) table << "-\n";
        else table << ratios[ratios.size() / 2] << " | " << ratios.back() << " (" << ratios.size() << " bounded)\n";
    }
    std::cout << table.str() << library.size() << " node types, " << kTrials * kPointsPerTrial << " points each, "
              << seconds << " s\n";
}

// Random networks of 6 to 20 nodes (every math, vector, noise and image type, unbounded quotients
// included) check that the rules compose: 300 graphs of 1000 points.
TEST(Bounds, RandomNetworksHoldEveryEvaluation) {
    constexpr int kGraphs = 300;
    std::vector<Sampled> runs(kGraphs);
    std::vector<std::string> errors(kGraphs);
    FakeImages images;
    addImages(images);
    std::atomic<int> unbounded{0};
    parallelFor(kGraphs, [&](int job) {
        std::mt19937_64 rng(static_cast<unsigned>(job) * 31337u + 5u);
        RandomGraph r(rng);
        const PinRef h = r.randomNetwork(6 + r.pick(15));
        r.builder().link(h.node, h.pin, r.builder().add(std::string(kOutputNodeType)), "displacement");
        Diagnostics diagnostics;
        auto evaluator = Evaluator::create(r.graph(), diagnostics, &images, kImageDir);
        if (!evaluator) {
            errors[static_cast<std::size_t>(job)] = diagnostics.empty() ? "does not evaluate" : formatDiagnostic(diagnostics[0]);
            return;
        }
        const SurfaceKind kind = kSurfaces[r.pick(4)];
        const GraphBounds bounds = graphBounds(r.graph(), evaluator->validated(), surfaceDomain(kind, {}), &images, kImageDir);
        unbounded += !bounds.height.bounded();
        for (long i = 0; i < 1000 / kSanitizedDivisor; ++i) {
            const std::array<double, 2> uv = randomUv(rng, i);
            runs[static_cast<std::size_t>(job)].add(evaluator->evaluate(surfacePoint(kind, uv[0], uv[1])).displacement,
                                                    bounds.height, [&] { return "on the " + std::string(surfaceName(kind)); });
        }
    });
    for (int g = 0; g < kGraphs; ++g) {
        SCOPED_TRACE("random network " + std::to_string(g));
        ASSERT_TRUE(errors[static_cast<std::size_t>(g)].empty()) << errors[static_cast<std::size_t>(g)];
        EXPECT_EQ(runs[static_cast<std::size_t>(g)].outside, 0) << runs[static_cast<std::size_t>(g)].firstOutside;
    }
    EXPECT_LT(unbounded, kGraphs / 2);  // most stay bounded, so the check has teeth
    RecordProperty("unbounded", unbounded.load());
}

}  // namespace
}  // namespace relevo
