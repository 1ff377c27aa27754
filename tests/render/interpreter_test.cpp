// Issue #13 item 2: the graph interpreter (core/graph_program.h, shaders/interpreter/) gives the
// values, derivatives and pixels of the generated programs, for every node type and shipped preset,
// and a structural edit on it compiles nothing.
#include <cctype>
#include <cmath>
#include <random>
#include <regex>
#include <sstream>

#include "core/graph_builder.h"
#include "core/shader_library.h"
#include "render_test_support.h"

namespace relevo::render_test {
namespace {

constexpr double kValueTolerance = 1e-5;  // relative to max(1, |value|)
constexpr int kPoints = 40;

bool near(double a, double b, double scale) {
    if (!std::isfinite(a) || !std::isfinite(b)) return a == b || (std::isnan(a) && std::isnan(b));
    return std::abs(a - b) <= kValueTolerance * std::max(1.0, scale);
}

// The float loops' operand codes and register count are the lowering's.
TEST(InterpreterOps, TheFloatLoopsConstantsAreTheLoweringsConstants) {
    const std::optional<std::string> text = shaderFile("interpreter/float_interpreter.glsl");
    ASSERT_TRUE(text);
    auto constant = [&](const std::string& name) {
        std::smatch m;
        const std::regex declaration("const int " + name + R"( = (-?\d+);)");
        return std::regex_search(*text, m, declaration) ? std::stoi(m[1].str()) : -1000;
    };
    EXPECT_EQ(constant("RELEVO_INTERP_FLOAT_REGISTERS"), kInterpreterFloatRegisters);
    EXPECT_EQ(constant("RELEVO_INTERP_ACCUMULATOR"), kInterpAccumulator);
    EXPECT_EQ(constant("RELEVO_INTERP_IMMEDIATE"), kInterpImmediate);
}

TEST(InterpreterOps, TheGlslOpCodesAreTheLoweringsOps) {
    const std::optional<std::string> text = shaderFile("interpreter/ops.glsl");
    ASSERT_TRUE(text);
    std::map<std::string, int> defined;
    static const std::regex define(R"(#define RELEVO_OP_([A-Z0-9_]+) (\d+))");
    for (std::sregex_iterator it(text->begin(), text->end(), define), end; it != end; ++it)
        defined[(*it)[1].str()] = std::stoi((*it)[2].str());
    const auto ops = interpreterOps();
    EXPECT_EQ(defined.size(), ops.size());
    for (std::size_t i = 0; i < ops.size(); ++i) {
        std::string name(ops[i]);
        for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        EXPECT_EQ(defined.count(name) ? defined[name] : -1, static_cast<int>(i)) << name;
    }
    // Every node type is an op, except the output, the surface-point nodes (registers 0..2) and the
    // reroute (lowered to its input's value).
    for (const NodeDef& def : nodeLibrary()) {
        const bool register_ = def.type == "position" || def.type == "uv" || def.type == "normal";
        EXPECT_EQ(interpreterOp(def.type) >= 0, def.type != kOutputNodeType && !register_ && def.type != "reroute") << def.type;
    }
}

class InterpreterTest : public RenderTest {
protected:
    // Values and jets of one probe on both paths.
    void compareProbe(MaterialRenderer& renderer, const std::vector<SurfacePoint>& points, const std::optional<PinRef>& probe,
                      const std::string& what) {
        const std::array<SurfaceTangent, 2> tangents = {partialTangents(true)[0], partialTangents(true)[3]};
        Diagnostics d;
        renderer.setEvaluationPath(EvaluationPath::Specialised);
        auto values = renderer.evaluate(points, probe, d);
        auto jets = renderer.evaluateJets(points, tangents, probe, d);
        renderer.setEvaluationPath(EvaluationPath::Interpreted);
        ASSERT_EQ(renderer.drawnPath(), EvaluationPath::Interpreted) << what << ": " << renderer.notInterpretable();
        auto interpreted = renderer.evaluate(points, probe, d);
        auto interpretedJets = renderer.evaluateJets(points, tangents, probe, d);
        ASSERT_TRUE(values && jets && interpreted && interpretedJets) << what << ": " << (d.empty() ? "" : d.front().message);
        for (std::size_t i = 0; i < points.size(); ++i)
            for (std::size_t c = 0; c < 3; ++c) {
                const double v = (*values)[i][c];
                EXPECT_PRED3(near, (*interpreted)[i][c], v, std::abs(v)) << what << " point " << i << " [" << c << "]";
                const auto& want = (*jets)[i];
                const auto& got = (*interpretedJets)[i];
                double scale = std::abs(want.value[c]);
                for (const auto& dk : want.derivatives) scale = std::max(scale, std::abs(dk[c]));
                EXPECT_PRED3(near, got.value[c], want.value[c], scale) << what << " jet value " << i;
                for (std::size_t k = 0; k < 2; ++k)
                    EXPECT_PRED3(near, got.derivatives[k][c], want.derivatives[k][c], scale) << what << " jet d" << k << " " << i;
            }
    }
};

TEST_F(InterpreterTest, EveryNodeTypeGivesTheGeneratedProgramsValuesAndDerivatives) {
    FakeImageLoader images;
    addFakeImages(images);
    std::mt19937 rng(1313);
    for (const NodeDef& def : nodeLibrary()) {
        NodeTypeGraph t = graphForNodeType(def);
        for (NodeId id : t.subjects) randomiseParams(t.graph, id, rng);
        MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
        Diagnostics d;
        ASSERT_TRUE(renderer.setGraph(t.graph, d)) << def.type;
        ASSERT_TRUE(renderer.interpretable()) << def.type << ": " << renderer.notInterpretable();
        const std::vector<SurfacePoint> points = randomPoints(kPoints, 4.0, 31);
        compareProbe(renderer, points, std::nullopt, def.type + " displacement");
        for (NodeId id : t.subjects) {
            const Node& node = *t.graph.findNode(id);
            const NodeDef& nodeDef = *findNodeDef(node.type);
            const auto& pins = nodeDef.type == kOutputNodeType ? nodeDef.inputs : nodeDef.outputs;
            for (const PinDef& pin : pins) compareProbe(renderer, points, PinRef{id, pin.name}, def.type + "." + pin.name);
        }
        if (HasFailure()) return;  // one type's failure is enough detail
    }
}

// The comparison can fail: another frequency on the interpreter's side is caught.
TEST_F(InterpreterTest, ADifferentGraphIsDetected) {
    Graph g;
    GraphBuilder b(g);
    const NodeId fbm = b.add("fbm");
    b.link(fbm, "out", b.add("output"), "displacement");
    MaterialRenderer specialised(nullptr, {}, maxTessLevel()), interpreted(nullptr, {}, maxTessLevel());
    Diagnostics d;
    ASSERT_TRUE(specialised.setGraph(g, d));
    g.findNode(fbm)->params["lacunarity"] = ParamValue::makeFloat(2.01);
    ASSERT_TRUE(interpreted.setGraph(g, d));
    interpreted.setEvaluationPath(EvaluationPath::Interpreted);
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 2.0, 5);
    auto a = specialised.evaluate(points, std::nullopt, d);
    auto c = interpreted.evaluate(points, std::nullopt, d);
    ASSERT_TRUE(a && c);
    int differ = 0;
    for (std::size_t i = 0; i < points.size(); ++i) differ += !near((*a)[i][0], (*c)[i][0], std::abs((*a)[i][0]));
    EXPECT_GT(differ, kPoints / 2);
}

RenderSettings presetSettings(const Graph& graph) {
    RenderSettings s = renderSettingsFor(graph.settings);
    s.maxTessLevel = 16;  // a few thousand triangles per patch: enough surface to compare, quick on llvmpipe
    return s;
}

TEST_F(InterpreterTest, ShippedPresetsDrawTheSamePixelsOnBothPaths) {
    for (const auto& path : shippedPresets()) {
        const Graph graph = loadPresetGraph(path);
        MaterialRenderer renderer(nullptr, path.parent_path().string(), maxTessLevel());
        Diagnostics d;
        if (!renderer.setGraph(graph, d)) continue;  // presets with images: covered per node type
        RenderSettings s = presetSettings(graph);
        OrbitCamera camera;
        camera.distance = 3.2;
        std::array<Image, 2> images[2];
        for (int path_ = 0; path_ < 2; ++path_) {
            renderer.setEvaluationPath(path_ ? EvaluationPath::Interpreted : EvaluationPath::Specialised);
            if (auto maps = renderer.bake(64, s, d)) s.heightRange = {maps->hmin, maps->hmax};
            images[path_][0] = drawVariant(renderer, ProgramKind::Tessellated, s, camera, 96, 72);
            images[path_][1] = drawVariant(renderer, ProgramKind::Pom, s, camera, 96, 72);
        }
        ASSERT_EQ(renderer.drawnPath(), EvaluationPath::Interpreted) << path;
        for (int v = 0; v < 2; ++v) {
            const ImageDifference diff = compareImages(images[0][v], images[1][v], 1);
            EXPECT_GT(diff.compared, 0) << path;
            EXPECT_EQ(diff.fractionOver, 0.0) << path << (v ? " POM" : " tessellated") << ": mean " << diff.meanAbs;
            EXPECT_EQ(countDifferent(coverageMask(images[0][v]), coverageMask(images[1][v])), 0) << path;
        }
    }
}

// The preview bakes heights alone when its normals do not come from the map (a value evaluation per
// texel instead of a jet): the same heights and range as the full bake, on both paths, with the
// undisplaced normal (0, 0, 1) beside them.
TEST_F(InterpreterTest, AHeightsOnlyBakeGivesTheFullBakesHeights) {
    for (const char* name : {"marble.json", "ridge.json", "rock.json"}) {
        const std::filesystem::path path = std::filesystem::path(RELEVO_SOURCE_DIR) / "materials" / name;
        const Graph graph = loadPresetGraph(path);
        MaterialRenderer renderer(nullptr, path.parent_path().string(), maxTessLevel());
        Diagnostics d;
        ASSERT_TRUE(renderer.setGraph(graph, d)) << name;
        const RenderSettings s = presetSettings(graph);
        ASSERT_TRUE(MaterialRenderer::heightsSuffice(s)) << name;
        for (EvaluationPath evaluation : {EvaluationPath::Specialised, EvaluationPath::Interpreted}) {
            renderer.setEvaluationPath(evaluation);
            const auto full = renderer.bake(48, s, d), heights = renderer.bake(48, s, d, false);
            ASSERT_TRUE(full && heights) << name;
            const double tolerance = 1e-5 * std::max(1.0, std::abs(full->hmax - full->hmin));
            EXPECT_NEAR(heights->hmin, full->hmin, tolerance) << name;
            EXPECT_NEAR(heights->hmax, full->hmax, tolerance) << name;
            int tilted = 0;
            for (std::size_t i = 0; i < full->heightNormal.size(); i += 4) {
                EXPECT_NEAR(heights->heightNormal[i], full->heightNormal[i], tolerance) << name << " texel " << i / 4;
                EXPECT_NEAR(heights->heightNormal[i + 3], 1.0f, 1e-6) << name;
                tilted += full->heightNormal[i + 3] < 0.9999f;
            }
            EXPECT_GT(tilted, 0) << name << ": the full bake's normals follow the relief";
            if (HasFailure()) return;
        }
    }
}

TEST_F(InterpreterTest, AStructuralEditDrawsWithoutACompile) {
    const Graph marble = loadPresetGraph(sourceDir() / "materials" / "marble.json");
    MaterialRenderer renderer(nullptr, (sourceDir() / "materials").string(), maxTessLevel());
    renderer.setEvaluationPath(EvaluationPath::Interpreted);
    Diagnostics d;
    ASSERT_TRUE(renderer.setGraph(marble, d));
    const RenderSettings s = presetSettings(marble);
    OrbitCamera camera;
    camera.distance = 3.2;
    const Image before = drawVariant(renderer, ProgramKind::Tessellated, s, camera, 64, 48);
    const std::size_t compiled = renderer.programsCompiled();
    Graph edited = marble;
    for (Node& n : edited.nodes)
        if (n.type == "add") n.type = "multiply";  // a new graph structure: the generated code would change
    ASSERT_TRUE(renderer.setGraph(edited, d));
    const Image after = drawVariant(renderer, ProgramKind::Tessellated, s, camera, 64, 48);
    EXPECT_EQ(renderer.programsCompiled(), compiled);
    EXPECT_GT(compareImages(before, after, 2).fractionOver, 0.01);  // and the picture did change
}

// A graph holding more values at once than the interpreter has registers (forty noise values, each
// read by two chains) and one with more images than it samples draw through their generated programs.
TEST_F(InterpreterTest, GraphsTheInterpreterCannotHoldFallBackToTheirPrograms) {
    Graph wide;
    GraphBuilder b(wide);
    NodeId sum = b.add("constant"), product = b.add("constant");
    for (int i = 0; i < 40; ++i) {
        const NodeId n = b.add("noise");
        wide.findNode(n)->params["frequency"] = ParamValue::makeFloat(1.0 + 0.1 * i);
        const NodeId a = b.add("add"), m = b.add("multiply");
        b.link(sum, "out", a, "a");
        b.link(n, "out", a, "b");
        b.link(product, "out", m, "a");
        b.link(n, "out", m, "b");
        sum = a;
        product = m;
    }
    const NodeId total = b.add("add");
    b.link(sum, "out", total, "a");
    b.link(product, "out", total, "b");
    b.link(total, "out", b.add("output"), "displacement");
    const ValidatedGraph v = validate(wide);
    ASSERT_TRUE(v.ok);
    const Result<GraphProgram> tooWide = lowerGraph(wide, v, {});
    ASSERT_FALSE(tooWide);
    EXPECT_EQ(tooWide.error().code, ErrorCode::Limit);
    EXPECT_NE(tooWide.error().message.find("registers"), std::string::npos) << tooWide.error().message;  // says which limit

    MaterialRenderer renderer(nullptr, {}, maxTessLevel());
    renderer.setEvaluationPath(EvaluationPath::Interpreted);
    Diagnostics d;
    ASSERT_TRUE(renderer.setGraph(wide, d));
    EXPECT_FALSE(renderer.interpretable());
    EXPECT_EQ(renderer.drawnPath(), EvaluationPath::Specialised);
    auto values = renderer.evaluate(randomPoints(4, 1.0, 2), std::nullopt, d);
    EXPECT_TRUE(values);

    Graph images;
    GraphBuilder ib(images);
    NodeId acc = ib.add("constant");
    for (int i = 0; i <= kInterpreterImages; ++i) {
        const NodeId img = ib.add("image_height");
        images.findNode(img)->params["path"] = ParamValue::makeString(kFakeImage);
        const NodeId a = ib.add("add");
        ib.link(acc, "out", a, "a");
        ib.link(img, "out", a, "b");
        acc = a;
    }
    ib.link(acc, "out", ib.add("output"), "displacement");
    const ValidatedGraph vi = validate(images);
    ASSERT_TRUE(vi.ok);
    const Result<GraphProgram> refused = lowerGraph(images, vi, {});
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::Limit);
    EXPECT_NE(refused.error().message.find("image nodes"), std::string::npos) << refused.error().message;  // says which limit
}

// A graph whose generated programs would take more uniform components than the driver allows is
// drawn through the interpreter (parameters in a buffer), with a warning; with the interpreter out of
// reach too, setGraph refuses it instead of failing at link time. The limit is lowered so that a
// small graph reaches it.
TEST_F(InterpreterTest, GraphsOverTheDriversUniformLimitTakeTheInterpreter) {
    Graph g;
    GraphBuilder b(g);
    NodeId p = b.add("transform");
    for (int i = 1; i < 24; ++i) {
        const NodeId t = b.add("transform");
        g.findNode(t)->params["translate"] = ParamValue::makeVec3(0.01 * i, 0, 0);
        b.link(p, "out", t, "p");
        p = t;
    }
    const NodeId noise = b.add("noise");
    b.link(p, "out", noise, "p").link(noise, "out", b.add("output"), "displacement");
    MaterialRenderer reference(nullptr, {}, maxTessLevel()), limited(nullptr, {}, maxTessLevel());
    limited.setUniformComponentLimit(300);  // 256 for the template, 24 transforms · 2 vec3 do not fit
    Diagnostics d, warnings;
    ASSERT_TRUE(reference.setGraph(g, d));
    EXPECT_TRUE(reference.notSpecialisable().empty()) << reference.notSpecialisable();
    ASSERT_TRUE(limited.setGraph(g, warnings));
    EXPECT_NE(limited.notSpecialisable().find("uniform components in a stage (the driver allows 300)"), std::string::npos)
        << limited.notSpecialisable();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].severity, Severity::Warning);
    EXPECT_NE(warnings[0].message.find("drawn through the graph interpreter"), std::string::npos) << warnings[0].message;
    EXPECT_EQ(limited.drawnPath(), EvaluationPath::Interpreted);  // though the path asked for is Specialised
    const std::vector<SurfacePoint> points = randomPoints(kPoints, 2.0, 9);
    auto want = reference.evaluate(points, std::nullopt, d);
    auto got = limited.evaluate(points, std::nullopt, d);
    ASSERT_TRUE(want && got);
    for (std::size_t i = 0; i < points.size(); ++i) EXPECT_PRED3(near, (*got)[i][0], (*want)[i][0], std::abs((*want)[i][0])) << i;

    // Too many registers for the interpreter as well (the fallback test's wide graph): refused.
    Graph wide;
    GraphBuilder w(wide);
    NodeId sum = w.add("constant"), product = w.add("constant");
    for (int i = 0; i < 40; ++i) {
        const NodeId n = w.add("noise");
        const NodeId a = w.add("add"), m = w.add("multiply");
        w.link(sum, "out", a, "a").link(n, "out", a, "b").link(product, "out", m, "a").link(n, "out", m, "b");
        sum = a;
        product = m;
    }
    const NodeId total = w.add("add");
    w.link(sum, "out", total, "a").link(product, "out", total, "b").link(total, "out", w.add("output"), "displacement");
    MaterialRenderer tiny(nullptr, {}, maxTessLevel());
    tiny.setUniformComponentLimit(260);
    Diagnostics refused;
    EXPECT_FALSE(tiny.setGraph(wide, refused));
    ASSERT_FALSE(refused.empty());
    EXPECT_EQ(refused.back().severity, Severity::Error);
    EXPECT_NE(refused.back().message.find("the graph interpreter cannot run it"), std::string::npos) << refused.back().message;
}

TEST(InterpreterLowering, ARightLeaningChainNeedsFewRegisters) {
    Graph g;
    GraphBuilder b(g);
    NodeId chain = b.add("noise");
    for (int i = 0; i < 200; ++i) {
        const NodeId a = b.add("add"), n = b.add("noise");
        b.link(n, "out", a, "a");  // the short side first in pin order: lowered last
        b.link(chain, "out", a, "b");
        chain = a;
    }
    b.link(chain, "out", b.add("output"), "displacement");
    const ValidatedGraph v = validate(g);
    ASSERT_TRUE(v.ok);
    auto program = lowerGraph(g, v, {});
    ASSERT_TRUE(program) << program.error().message;
    EXPECT_LE(program->registers, kInterpreterSurfaceRegisters + 3);
    // Displacement and the default probe: each node once per entry, the base colour a constant.
    EXPECT_EQ(program->instructions, 2 * 401 + 1);
}

int preloads(const GraphProgram& p, InterpreterEntry e) {  // the entry's preload header's count
    return p.code[static_cast<std::size_t>(4 * (kInterpreterEntries + static_cast<int>(e)) + 1)];
}
// noise + c0 + c1 + … (n constants added one by one), through abs (the arithmetic family: the full
// loops) when `full`.
Graph chainOfConstants(int n, bool full) {
    Graph g;
    GraphBuilder b(g);
    NodeId chain = b.add("noise");
    for (int i = 0; i < n; ++i) {
        const NodeId a = b.add("add"), c = b.add("constant");
        b.set(c, "value", ParamValue::makeFloat(0.01 * i));
        b.link(c, "out", a, "a");
        b.link(chain, "out", a, "b");
        chain = a;
    }
    if (full) {
        const NodeId abs = b.add("abs");
        b.link(chain, "out", abs, "x");
        chain = abs;
    }
    b.link(chain, "out", b.add("output"), "displacement");
    return g;
}

// Constants are preloaded into their registers (no pass of the instruction switch) unless holding
// them all from the start would overflow the registers: forty constants summed one by one fit only as
// instructions, each read right after it is made.
TEST(InterpreterLowering, ConstantsArePreloadedUnlessTheyWouldOverflowTheRegisters) {
    const Graph few = chainOfConstants(3, true), many = chainOfConstants(40, true);
    const ValidatedGraph vf = validate(few), vm = validate(many);
    ASSERT_TRUE(vf.ok && vm.ok);
    auto small = lowerGraph(few, vf, {});
    ASSERT_TRUE(small) << small.error().message;
    EXPECT_EQ(preloads(*small, InterpreterEntry::Displacement), 3);
    EXPECT_EQ(preloads(*small, InterpreterEntry::BaseColor), 1);  // the output's own colour
    EXPECT_TRUE(small->constantBaseColor);
    auto large = lowerGraph(many, vm, {});
    ASSERT_TRUE(large) << large.error().message;  // interpretable: the constants stayed instructions
    EXPECT_EQ(preloads(*large, InterpreterEntry::Displacement), 0);
    EXPECT_LE(large->registers, kInterpreterRegisters);
}

// In the float loops a chain reads the previous instruction's result from the accumulator and its
// constants as immediates: no constant is preloaded, and only the entry's result is stored.
TEST(InterpreterLowering, FloatLoopsReadTheAccumulatorAndImmediatesAndStoreOnlyWhatIsRead) {
    const Graph g = chainOfConstants(3, false);
    const ValidatedGraph v = validate(g);
    ASSERT_TRUE(v.ok);
    auto program = lowerGraph(g, v, {});
    ASSERT_TRUE(program) << program.error().message;
    ASSERT_TRUE(program->floatValues);
    EXPECT_EQ(preloads(*program, InterpreterEntry::Displacement), 0);
    const auto texel = [&](int t, int lane) { return program->code[static_cast<std::size_t>(4 * t + lane)]; };
    const int phase = texel(0, 0);  // the displacement's only phase: the noise, then the three adds
    ASSERT_EQ(texel(0, 1), 1);
    ASSERT_EQ(texel(phase, 1), 1);
    ASSERT_EQ(texel(phase, 3), 3);
    for (int k = 0; k < 3; ++k) {
        const int ins = texel(phase, 2) + 2 * k;
        SCOPED_TRACE("add " + std::to_string(k));
        EXPECT_EQ(texel(ins, 0), interpreterOp("add"));
        EXPECT_EQ(texel(ins + 1, 0), kInterpImmediate);  // a: the constant
        EXPECT_FLOAT_EQ(program->params[static_cast<std::size_t>(4 * texel(ins, 2))], static_cast<float>(0.01 * k));
        if (k == 0) EXPECT_GE(texel(ins + 1, 1), 0);  // b: the noise, from its register
        else EXPECT_EQ(texel(ins + 1, 1), kInterpAccumulator);  // b: the previous add
        if (k < 2) EXPECT_EQ(texel(ins, 1), kInterpNoStore);
        else EXPECT_EQ(texel(ins, 1), texel(0, 2));  // the result, in the entry's result register
    }
}

// A float graph of every float op of the core: split of the position, Perlin noise, add, subtract,
// multiply, max, min with constants, stripes; then `summedConstants` constants added one by one.
Graph floatCoreGraph(int summedConstants = 0) {
    Graph g;
    GraphBuilder b(g);
    const NodeId split = b.add("split"), noise = b.add("noise");
    b.link(b.add("position"), "out", split, "v");
    auto binary = [&](const char* type, NodeId a, const char* pinA, NodeId c, const char* pinB) {
        const NodeId n = b.add(type);
        b.link(a, pinA, n, "a");
        b.link(c, pinB, n, "b");
        return n;
    };
    NodeId n = binary("add", split, "x", noise, "out");
    n = binary("subtract", n, "out", split, "y");
    n = binary("multiply", n, "out", split, "z");
    n = binary("max", n, "out", b.constant(-0.3), "out");
    n = binary("min", n, "out", b.constant(0.4), "out");
    const NodeId stripes = b.add("stripes");
    b.link(n, "out", stripes, "x");
    n = stripes;
    for (int i = 0; i < summedConstants; ++i) n = binary("add", b.constant(0.01 * i), "out", n, "out");
    b.link(n, "out", b.add("output"), "displacement");
    return g;
}

// Graphs whose switch runs only float ops of the core take the float loops; a vector value, a splat
// or a family's node takes the full ones.
TEST(InterpreterLowering, GraphsOfFloatCoreOpsTakeTheFloatLoops) {
    auto floatValues = [](const Graph& g) {
        const ValidatedGraph v = validate(g);
        EXPECT_TRUE(v.ok);
        auto program = lowerGraph(g, v, {});
        EXPECT_TRUE(program) << program.error().message;
        return program && program->floatValues;
    };
    EXPECT_TRUE(floatValues(floatCoreGraph()));
    EXPECT_TRUE(floatValues(loadPresetGraph(std::filesystem::path(RELEVO_SOURCE_DIR) / "materials" / "marble.json")));
    auto withNode = [](const char* type, const char* pin) {  // position → type → split.x → output
        Graph g;
        GraphBuilder b(g);
        const NodeId n = b.add(type), split = b.add("split");
        b.link(b.add("position"), "out", n, pin);
        b.link(n, "out", split, "v");
        b.link(split, "x", b.add("output"), "displacement");
        return g;
    };
    EXPECT_FALSE(floatValues(withNode("add", "a")));  // a vec3 add
    EXPECT_FALSE(floatValues(withNode("abs", "x")));  // the arithmetic family
    Graph splat;  // a float into a vec3 pin
    GraphBuilder b(splat);
    const NodeId add = b.add("add"), split = b.add("split");
    b.link(b.add("noise"), "out", add, "a");
    b.link(b.add("position"), "out", add, "b");
    b.link(add, "out", split, "v");
    b.link(split, "y", b.add("output"), "displacement");
    EXPECT_FALSE(floatValues(splat));
    Graph vectorConstant;  // a vec3 constant, preloaded, split
    GraphBuilder c(vectorConstant);
    const NodeId split3 = c.add("split");
    c.link(c.add("constant_vec3"), "out", split3, "v");
    c.link(split3, "z", c.add("output"), "displacement");
    EXPECT_FALSE(floatValues(vectorConstant));
    // A balanced sum of 512 noise nodes holds ten values at once: more than the float registers; one
    // of 32 holds six.
    auto balancedSum = [](int n) {
        Graph g;
        GraphBuilder w(g);
        std::vector<NodeId> level;
        for (int i = 0; i < n; ++i) level.push_back(w.add("noise"));
        while (level.size() > 1) {
            std::vector<NodeId> sums;
            for (std::size_t i = 0; i < level.size(); i += 2) {
                const NodeId add = w.add("add");
                w.link(level[i], "out", add, "a");
                w.link(level[i + 1], "out", add, "b");
                sums.push_back(add);
            }
            level = sums;
        }
        w.link(level[0], "out", w.add("output"), "displacement");
        return g;
    };
    EXPECT_FALSE(floatValues(balancedSum(512)));
    EXPECT_TRUE(floatValues(balancedSum(32)));
}

// The float loops give the generated programs' values and derivatives for every node of the float
// graph, with its constants preloaded and, past the registers, as instructions.
TEST_F(InterpreterTest, TheFloatLoopsGiveTheGeneratedProgramsValuesAndDerivatives) {
    // Forty constants summed one by one: read as immediates.
    const Graph many = floatCoreGraph(40);
    {
        const ValidatedGraph v = validate(many);
        auto program = lowerGraph(many, v, {});
        ASSERT_TRUE(program) << program.error().message;
        ASSERT_TRUE(program->floatValues);
    }
    for (const Graph& g : {floatCoreGraph(), many}) {
        MaterialRenderer renderer(nullptr, {}, maxTessLevel());
        Diagnostics d;
        ASSERT_TRUE(renderer.setGraph(g, d));
        ASSERT_TRUE(renderer.interpretable()) << renderer.notInterpretable();
        const std::vector<SurfacePoint> points = randomPoints(kPoints, 4.0, 17);
        compareProbe(renderer, points, std::nullopt, "displacement");
        for (const Node& node : g.nodes)
            for (const PinDef& pin : findNodeDef(node.type)->outputs)
                compareProbe(renderer, points, PinRef{node.id, pin.name}, node.type + "." + pin.name);
    }
}

}  // namespace
}  // namespace relevo::render_test

namespace relevo::render_test {
namespace {

// Node previews' one-pass trace (MaterialRenderer::evaluateNodes) gives each node's first output as a
// pass of its own would, for the shipped presets and every node type's graph.
TEST_F(InterpreterTest, OneTracedPassGivesEveryNodesOwnValues) {
    FakeImageLoader images;
    addFakeImages(images);
    std::vector<Graph> graphs;
    for (const auto& path : shippedPresets()) graphs.push_back(loadPresetGraph(path));
    for (const NodeDef& def : nodeLibrary()) graphs.push_back(graphForNodeType(def).graph);
    const std::vector<SurfacePoint> points = randomPoints(48, 2.0, 8);
    int compared = 0;
    for (const Graph& g : graphs) {
        MaterialRenderer renderer(&images, kFakeBaseDir, maxTessLevel());
        renderer.setEvaluationPath(EvaluationPath::Interpreted);
        Diagnostics d;
        if (!renderer.setGraph(g, d)) continue;  // a preset's own images: covered by the node-type graphs
        const auto all = renderer.evaluateNodes(points, d);
        ASSERT_TRUE(all);
        for (const Node& n : g.nodes) {
            const NodeDef& def = *findNodeDef(n.type);
            if (def.outputs.empty()) continue;
            if (n.type == "reroute") {  // no preview of its own: its value is its input's (core/graph_program.cpp)
                EXPECT_FALSE(all->count(n.id));
                continue;
            }
            ASSERT_TRUE(all->count(n.id)) << n.type;
            const auto one = renderer.evaluate(points, PinRef{n.id, def.outputs.front().name}, d);
            ASSERT_TRUE(one);
            for (std::size_t i = 0; i < points.size(); ++i)
                for (std::size_t c = 0; c < 3; ++c, ++compared)
                    EXPECT_PRED3(near, all->at(n.id)[i][c], (*one)[i][c], std::abs((*one)[i][c])) << n.type << " node " << n.id;
        }
    }
    EXPECT_GT(compared, 1000);
}

}  // namespace
}  // namespace relevo::render_test
