// Where the GPU's float32 cannot follow the double-precision reference: an estimate of how far the
// noise, fractal, stripes and sin nodes' GPU results stray from the CPU's because their arguments are
// rounded to float32, and the validation warnings it gives (docs/LIMITS.md, "Float32 precision on
// the GPU"). An estimate, not a bound: it predicts where the GPU leaves kGpuResultTolerance of the CPU.
#pragma once
#include <optional>
#include <string>

#include "core/diagnostic.h"
#include "core/noise_functions.h"

namespace relevo {

class Graph;
struct ValidatedGraph;

// The accuracy a GPU result should keep against the CPU reference.
inline constexpr double kGpuResultTolerance = 1e-3;

// float32 spacing at magnitude m: 2^(floor(log2 m) − 23) (the subnormal spacing 2⁻¹⁴⁹ below 2⁻¹²⁶).
double float32Ulp(double magnitude);

// The estimated largest |gpu − cpu| of each node over inputs of magnitude ≤ inputMagnitude per
// component (the noise nodes' p, stripes' and sin's x).
enum class FractalKind { Fbm, Turbulence, Ridged };
double noiseFloatError(double inputMagnitude, double frequency, double amplitude, double offsetMagnitude);
double fractalFloatError(FractalKind kind, double inputMagnitude, const FractalParams& f, double ridgeOffset = 1.0);
double stripesFloatError(double inputMagnitude, double frequency);
double sinFloatError(double inputMagnitude);

// The warning for one node, or nothing when its estimated error stays within kGpuResultTolerance
// (or its input is unbounded: nothing can be said). `type` is the node type; params in its
// definition's order as Graph::param gives them.
struct PrecisionCheck {
    std::string type;
    int nodeId = -1;
    double inputMagnitude = 0.0;
    FractalParams fractal;      // noise: frequency and amplitude only
    double offsetMagnitude = 0.0;  // noise: max |offset| component
    double ridgeOffset = 1.0;   // ridged_multifractal
};
std::optional<std::string> precisionWarning(const PrecisionCheck& check);

// The warnings of a valid graph (validated.ok), over the base surface of its settings: each node's
// input magnitude comes from the guaranteed bounds (core/bounds.h).
Diagnostics float32PrecisionWarnings(const Graph& graph, const ValidatedGraph& validated);

}  // namespace relevo
