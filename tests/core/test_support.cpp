// Helpers shared by the core tests.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace relevo::test {

Evaluator evaluatorFor(const Graph& graph) {
    Diagnostics d;
    auto e = Evaluator::create(graph, d);
    if (!e) {
        std::string all;
        for (const auto& x : d) all += formatDiagnostic(x) + "\n";
        ADD_FAILURE() << "graph does not evaluate:\n" << all;
        throw std::runtime_error("no evaluator");
    }
    return std::move(*e);
}

std::vector<SurfacePoint> randomPoints(int count, double extent, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> box(-extent, extent), unit(0.0, 1.0);
    std::vector<SurfacePoint> points;
    for (int i = 0; i < count; ++i) {
        SurfacePoint p;
        p.position = {box(rng), box(rng), box(rng)};
        p.uv = {unit(rng), unit(rng)};
        const double len = std::sqrt(p.position[0] * p.position[0] + p.position[1] * p.position[1] + p.position[2] * p.position[2]);
        p.normal = len > 0 ? std::array<double, 3>{p.position[0] / len, p.position[1] / len, p.position[2] / len}
                           : std::array<double, 3>{0, 0, 1};
        points.push_back(p);
    }
    return points;
}

bool hasErrorContaining(const Diagnostics& diagnostics, const std::string& text) {
    for (const auto& d : diagnostics)
        if (d.severity == Severity::Error && d.message.find(text) != std::string::npos) return true;
    return false;
}

}  // namespace relevo::test
