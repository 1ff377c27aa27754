// Issue #12 item 7: the float32 precision warning (core/float_precision.h) fires exactly where the
// GPU (llvmpipe) leaves 1e-3 of the CPU reference. Each sweep doubles a frequency (or adds an
// octave) per step; at each step the warning of validate() is compared with the largest |gpu − cpu|
// of the node over points of the graph's own surface (the unit sphere), given to the GPU as float32
// as the surface's own evaluation would be and to the CPU in double.
//
// One step of slack: the warning is an estimate of the largest error over the whole surface, the
// test measures it at finitely many points, and both move by a factor of about 2 per step (one
// float32 binade of the argument). Where the estimated and the measured error sit within a factor
// of 2 of each other on either side of 1e-3, they may disagree for the one step the threshold falls
// in; any other disagreement fails.
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

#include "core/eval.h"
#include "core/float_precision.h"
#include "core/graph_builder.h"
#include "core/surface.h"
#include "core/validate.h"
#include "render_test_support.h"

namespace relevo::render_test {
namespace {

// Points of the unit sphere (the graph's default surface) at random uv, exact in double.
std::vector<SurfacePoint> spherePoints(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<SurfacePoint> points;
    for (int i = 0; i < count; ++i) {
        const double u = unit(rng), v = unit(rng);
        const SurfaceFrame f = evaluateSurface(SurfaceKind::Sphere, u, v);
        points.push_back({f.position, {u, v}, f.normal});
    }
    return points;
}

// A graph whose node `subject` is the one under test, for one sweep step.
struct SweepGraph {
    Graph graph;
    NodeId subject = -1;
};

struct Step {
    double value = 0.0;
    bool warned = false;
    double gpuError = 0.0;
    bool diverged() const { return gpuError > kGpuResultTolerance; }
    bool agrees() const { return warned == diverged(); }
};

class FloatPrecisionGpuTest : public RenderTest {
protected:
    // Runs the sweep over `values` and checks the warning against the GPU at every step.
    void sweep(const std::string& name, const std::vector<double>& values, const std::function<SweepGraph(double)>& make) {
        const std::vector<SurfacePoint> points = spherePoints(1024, 12);
        MaterialRenderer renderer(nullptr, {}, maxTessLevel());
        std::vector<Step> steps;
        for (double value : values) {
            const SweepGraph s = make(value);
            Step step{value};
            const ValidatedGraph validated = validate(s.graph);
            ASSERT_TRUE(validated.ok) << name << " at " << value;
            for (const Diagnostic& d : validated.diagnostics)
                step.warned = step.warned || (d.severity == Severity::Warning && d.nodeId == s.subject);
            Diagnostics diagnostics;
            ASSERT_TRUE(renderer.setGraph(s.graph, diagnostics)) << name;
            auto cpu = Evaluator::create(s.graph, diagnostics);
            ASSERT_TRUE(cpu) << name;
            auto gpu = renderer.evaluate(points, PinRef{s.subject, "out"}, diagnostics);
            ASSERT_TRUE(gpu) << name;
            for (std::size_t i = 0; i < points.size(); ++i)
                step.gpuError = std::max(step.gpuError, std::abs((*gpu)[i][0] - cpu->evaluateNode(points[i], s.subject)[0][0]));
            steps.push_back(step);
        }
        report(name, steps);
        check(name, steps);
    }

private:
    static void report(const std::string& name, const std::vector<Step>& steps) {
        std::cout << name << ":\n";
        for (const Step& s : steps)
            std::cout << "  " << s.value << ": gpu error " << s.gpuError << (s.warned ? ", warned" : "")
                      << (s.agrees() ? "" : "  <- disagrees") << "\n";
    }

    static void check(const std::string& name, const std::vector<Step>& steps) {
        // The warning turns on once and stays on: the estimate grows with the swept value.
        std::size_t threshold = steps.size();
        for (std::size_t i = 0; i < steps.size(); ++i)
            if (steps[i].warned) {
                threshold = i;
                break;
            }
        for (std::size_t i = threshold; i < steps.size(); ++i) EXPECT_TRUE(steps[i].warned) << name << " step " << i;
        // Both sides visited, with agreement away from the threshold.
        ASSERT_GE(threshold, 2u) << name << ": the sweep starts too close to the threshold";
        ASSERT_LE(threshold + 2, steps.size()) << name << ": the sweep ends too close to the threshold";
        int disagreements = 0;
        for (std::size_t i = 0; i < steps.size(); ++i) {
            if (steps[i].agrees()) continue;
            ++disagreements;
            EXPECT_TRUE(i + 1 == threshold || i == threshold)
                << name << " at " << steps[i].value << ": gpu error " << steps[i].gpuError << (steps[i].warned ? " but" : " without")
                << " a warning, away from the threshold at " << steps[threshold].value;
        }
        EXPECT_LE(disagreements, 1) << name;
    }
};

// 1.5 · 2^k: mid-binade values, so each step moves the arguments one float32 binade.
std::vector<double> doublings(int from, int to) {
    std::vector<double> v;
    for (int k = from; k <= to; ++k) v.push_back(1.5 * std::ldexp(1.0, k));
    return v;
}

// p → fractal `type` → output, with the fractal's parameters.
SweepGraph fractalGraph(const std::string& type, double frequency, int octaves, double lacunarity) {
    SweepGraph s;
    GraphBuilder b(s.graph);
    s.subject = b.add(type);
    b.set(s.subject, "frequency", ParamValue::makeFloat(frequency));
    b.set(s.subject, "octaves", ParamValue::makeInt(octaves));
    b.set(s.subject, "lacunarity", ParamValue::makeFloat(lacunarity));
    b.link(s.subject, "out", b.add("output"), "displacement");
    return s;
}

// position · scale (a transform) → node `type` with `param` = value → output.
SweepGraph scaledGraph(const std::string& type, double scale, const char* param, double value) {
    SweepGraph s;
    GraphBuilder b(s.graph);
    const NodeId transform = b.add("transform");
    b.set(transform, "scale", ParamValue::makeVec3(scale, scale, scale));
    s.subject = b.add(type);
    b.set(s.subject, param, ParamValue::makeFloat(value));
    b.link(transform, "out", s.subject, "p");
    b.link(s.subject, "out", b.add("output"), "displacement");
    return s;
}

// A fractal of 6 octaves (lacunarity 2) on position · 64: frequency ≤ 1000 alone cannot reach the
// threshold on the unit sphere with lacunarity 2.
SweepGraph scaledFractal(const std::string& type, double frequency) {
    SweepGraph s = scaledGraph(type, 64.0, "frequency", frequency);
    s.graph.findNode(s.subject)->params["octaves"] = ParamValue::makeInt(6);
    return s;
}

TEST_F(FloatPrecisionGpuTest, FbmFrequency) {
    sweep("fbm on position · 64, 6 octaves, lacunarity 2, frequency", doublings(-1, 9), [](double f) { return scaledFractal("fbm", f); });
}

TEST_F(FloatPrecisionGpuTest, FbmLacunarity616Frequency) {
    sweep("fbm, 4 octaves, lacunarity 6.16, frequency", doublings(-3, 9), [](double f) { return fractalGraph("fbm", f, 4, 6.16); });
}

TEST_F(FloatPrecisionGpuTest, FbmOctaves) {
    std::vector<double> octaves;
    for (int n = 1; n <= 12; ++n) octaves.push_back(n);
    sweep("fbm, lacunarity 8, octaves", octaves, [](double n) { return fractalGraph("fbm", 1.0, int(n), 8.0); });
}

TEST_F(FloatPrecisionGpuTest, TurbulenceFrequency) {
    sweep("turbulence on position · 64, 6 octaves, lacunarity 2, frequency", doublings(-1, 9),
          [](double f) { return scaledFractal("turbulence", f); });
}

TEST_F(FloatPrecisionGpuTest, RidgedFrequency) {
    sweep("ridged_multifractal on position · 64, 6 octaves, lacunarity 2, frequency", doublings(-1, 9),
          [](double f) { return scaledFractal("ridged_multifractal", f); });
}

TEST_F(FloatPrecisionGpuTest, RidgedOctaves) {
    std::vector<double> octaves;
    for (int n = 1; n <= 12; ++n) octaves.push_back(n);
    sweep("ridged_multifractal, lacunarity 8, octaves", octaves,
          [](double n) { return fractalGraph("ridged_multifractal", 1.0, int(n), 8.0); });
}

TEST_F(FloatPrecisionGpuTest, NoiseFrequency) {
    sweep("noise on position · 64, frequency", doublings(-1, 9), [](double f) { return scaledGraph("noise", 64.0, "frequency", f); });
}

// x · c for the position's x (a multiply node whose "out" feeds the subject).
NodeId scaledX(GraphBuilder& b, double c) {
    const NodeId split = b.add("split");
    b.link(b.add("position"), "out", split, "v");
    const NodeId scale = b.add("multiply");
    b.link(split, "x", scale, "a");
    b.link(b.constant(c), "out", scale, "b");
    return scale;
}

TEST_F(FloatPrecisionGpuTest, StripesFrequency) {
    sweep("stripes of x, frequency", doublings(0, 15), [](double f) {
        SweepGraph s;
        GraphBuilder b(s.graph);
        const NodeId scale = scaledX(b, f / 1000.0 < 1.0 ? 1.0 : f / 1000.0);
        s.subject = b.add("stripes");
        b.set(s.subject, "frequency", ParamValue::makeFloat(std::min(f, 1000.0)));
        b.link(scale, "out", s.subject, "x");
        b.link(s.subject, "out", b.add("output"), "displacement");
        return s;
    });
}

TEST_F(FloatPrecisionGpuTest, SinArgument) {
    sweep("sin of x · c, c", doublings(0, 16), [](double c) {
        SweepGraph s;
        GraphBuilder b(s.graph);
        const NodeId scale = scaledX(b, c);
        s.subject = b.add("sin");
        b.link(scale, "out", s.subject, "x");
        b.link(s.subject, "out", b.add("output"), "displacement");
        return s;
    });
}

}  // namespace
}  // namespace relevo::render_test
