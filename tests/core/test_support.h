// Helpers shared by the core tests.
#pragma once
#include <random>
#include <string>

#include "core/eval.h"
#include "core/graph.h"

namespace relevo::test {

inline std::string sourcePath(const std::string& relative) { return std::string(RELEVO_SOURCE_DIR) + "/" + relative; }
inline std::string testPath(const std::string& relative) { return std::string(RELEVO_TEST_DIR) + "/" + relative; }

// Builds an evaluator or fails the test with every diagnostic.
Evaluator evaluatorFor(const Graph& graph);

// Deterministic random surface points in a box, with uv in [0, 1]² and a unit normal.
std::vector<SurfacePoint> randomPoints(int count, double extent, unsigned seed = 1234);

// Has a diagnostic that is an error and whose message contains text.
bool hasErrorContaining(const Diagnostics& diagnostics, const std::string& text);

}  // namespace relevo::test
