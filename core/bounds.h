// Guaranteed bounds of a graph's values over a whole surface, by interval analysis (docs/MATH.md
// "Interval analysis of a graph"). Each node type brings its own rule (NodeDef::bounds) mapping
// bounds of its inputs to bounds of its outputs; graphBounds runs the rules in the evaluator's order.
// The guarantee: every value the CPU evaluator (core/eval.h) computes at a point of the domain lies
// in the bounds (Interval::admits), rounding included.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/interval.h"
#include "core/types.h"

namespace relevo {

// Declared in core/graph.h, core/validate.h, core/image.h and core/surface.h, which include this
// header through core/node_def.h.
class Graph;
struct ValidatedGraph;
class ImageLoader;
struct ImagePixels;
struct SurfaceShape;
enum class SurfaceKind;
using NodeId = int;

// Bounds of one value flowing through the graph, over every point of a domain.
struct ValueBounds {
    PinType type = PinType::Float;
    std::array<Interval, 3> c{};  // per component; past the type's dimension [0, 0]
    // Lipschitz bound along the surface: the value changes by at most rate · s when the surface point
    // moves a distance s (object units) over the surface; for vectors, the change's Euclidean norm.
    // Infinite where no bound is known (e.g. uv at the sphere's poles, √x near 0).
    double rate = 0.0;
    // The highest spatial frequency present, in cycles per object unit along the surface: an estimate
    // from the rules of docs/MATH.md, "Interval analysis of a graph" (kinks of abs, min, clamp … are
    // not counted), not a guarantee.
    double frequency = 0.0;

    const Interval& operator[](int i) const { return c[static_cast<std::size_t>(i)]; }
    Interval& operator[](int i) { return c[static_cast<std::size_t>(i)]; }
    double magnitude() const;  // max |component| over the type's dimension (inf when one is unbounded)
    bool bounded() const;      // every component within the dimension bounded
};

// A constant of a pin type (rate and frequency 0); components past the dimension stay [0, 0].
ValueBounds constantBounds(PinType type, const std::array<double, 3>& value);
// The bounds of convertValue(value, to): a splatted float repeats its interval, and its rate grows by
// √dimension (the change of (x, x, x) is √3 times that of x).
ValueBounds convertBounds(const ValueBounds& value, PinType to);
// rate · factor for Lipschitz products, where 0 wins over inf: a constant stays constant however
// fast its input moves (0 · inf would be NaN).
double rateProduct(double a, double b);

// What an image node reads, as ImageSampler samples it: the range of each channel r, g, b, a — a
// channel past the image's count reads its last one — and the size for frequencies. An empty image
// samples as 0; a channel holding inf or NaN is entire().
struct ImageBounds {
    int width = 0;
    int height = 0;
    std::array<Interval, 4> channels{};
};
ImageBounds imageBounds(const ImagePixels& pixels);

// Where the surface point can be: boxes for its position, uv and normal, and how fast uv and the
// normal change per object unit moved over the surface.
struct BoundsDomain {
    std::array<Interval, 3> position;
    std::array<Interval, 2> uv;
    std::array<Interval, 3> normal;
    double uvRate = 0.0;      // |d uv / d s|: infinite where the parametrisation degenerates (sphere poles)
    double normalRate = 0.0;  // |d N / d s|: the largest principal curvature
};

// The whole base surface (core/surface.h), uv in [0, 1]². Boxes hold every evaluateSurface() result.
BoundsDomain surfaceDomain(SurfaceKind kind, const SurfaceShape& shape);

struct GraphBounds {
    Interval height;            // of the output's displacement h, before the material's heightScale
    double maxFrequency = 0.0;  // frequency of h (ValueBounds::frequency)
    double rate = 0.0;          // Lipschitz bound of h along the surface (ValueBounds::rate)
    std::map<NodeId, std::vector<ValueBounds>> nodes;  // every node's outputs, in its definition's order
    Diagnostics diagnostics;    // images that could not be read (their nodes' bounds are entire())
};

// Bounds of the output node's displacement over the domain. Requires validated.ok (else the height
// is entire()). Images are read like Evaluator::create does: relative paths against baseDir.
GraphBounds graphBounds(const Graph& graph, const ValidatedGraph& validated, const BoundsDomain& domain,
                        ImageLoader* images = nullptr, const std::string& baseDir = {});

}  // namespace relevo
