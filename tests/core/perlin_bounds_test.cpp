// The bounds of Perlin noise that interval analysis uses (core/noise_bounds.h), proven here by branch
// and bound, compared with a dense evaluation of the same maximum, and checked against samples of
// the noise itself. The derivation is docs/MATH.md "Bounds of Perlin's improved noise".
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "core/noise_bounds.h"
#include "core/perlin.h"

namespace relevo {
namespace {

double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double fadeDerivative(double t) { return 30 * t * t * (t * (t - 2) + 1); }

// The twelve gradients of Perlin's grad().
constexpr int kGradients[12][3] = {{1, 1, 0},  {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1},  {-1, 0, 1},
                                   {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};

// An interval of reals (no rounding care needed: the margins proven are 10¹⁰ times the rounding).
struct Range {
    double lo, hi;
};
Range operator+(Range a, Range b) { return {a.lo + b.lo, a.hi + b.hi}; }
Range operator*(Range a, Range b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Range scaled(double s, Range a) { return s >= 0 ? Range{s * a.lo, s * a.hi} : Range{s * a.hi, s * a.lo}; }
double magnitude(Range a) { return std::max(std::abs(a.lo), std::abs(a.hi)); }

using Point = std::array<double, 3>;
struct Box {
    Point lo, hi;
};

// The corner bound: Σ_c w_c(x) · m(x − c), m(d) = the sum of the two largest |d_i| (the best of the
// twelve gradients for that corner). |noise(x)| ≤ cornerBound(x − floor(x)).
double cornerBound(const Point& p) {
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
        double w = 1, d[3];
        for (int k = 0; k < 3; ++k) {
            const int b = (c >> k) & 1;
            w *= b ? fade(p[k]) : 1 - fade(p[k]);
            d[k] = std::abs(p[k] - b);
        }
        std::sort(d, d + 3);
        sum += w * (d[1] + d[2]);
    }
    return sum;
}

// An upper bound of cornerBound over a box inside [0, ½]³: the smaller of (a) each term's weight at
// its largest times m at its largest (w falls and m grows with the distance to the corner) and (b)
// the mean value form: the value at the centre plus Σ_k sup|∂_k| · half-width, with the partial
// derivatives bounded by interval arithmetic. (b) is second order near a smooth maximum.
double cornerBoundOver(const Box& box) {
    double direct = 0;
    Range partial[3] = {{0, 0}, {0, 0}, {0, 0}};
    for (int c = 0; c < 8; ++c) {
        Range distance[3], weight1d[3], weight1dSlope[3];
        for (int k = 0; k < 3; ++k) {
            const int b = (c >> k) & 1;
            // |x − b| and the 1-D weight 1 − fade(|x − b|); on [0, ½] fade' grows with x.
            distance[k] = b ? Range{1 - box.hi[k], 1 - box.lo[k]} : Range{box.lo[k], box.hi[k]};
            weight1d[k] = {1 - fade(distance[k].hi), 1 - fade(distance[k].lo)};
            const Range slope{fadeDerivative(box.lo[k]), fadeDerivative(box.hi[k])};
            weight1dSlope[k] = b ? slope : scaled(-1, slope);
        }
        double lo[3] = {distance[0].lo, distance[1].lo, distance[2].lo}, hi[3] = {distance[0].hi, distance[1].hi, distance[2].hi};
        std::sort(lo, lo + 3);
        std::sort(hi, hi + 3);
        const Range m{lo[1] + lo[2], hi[1] + hi[2]};
        const Range w = weight1d[0] * weight1d[1] * weight1d[2];
        direct += w.hi * m.hi;
        for (int k = 0; k < 3; ++k) {
            const int o1 = (k + 1) % 3, o2 = (k + 2) % 3;
            const Range dw = weight1dSlope[k] * weight1d[o1] * weight1d[o2];
            // ∂m/∂x_k = ±1 while |d_k| is among the two largest, else 0.
            const bool surely = distance[k].lo >= distance[o1].hi || distance[k].lo >= distance[o2].hi;
            const bool never = distance[k].hi < distance[o1].lo && distance[k].hi < distance[o2].lo;
            const Range in = surely ? Range{1, 1} : never ? Range{0, 0} : Range{0, 1};
            const Range dm = (c >> k) & 1 ? scaled(-1, in) : in;
            partial[k] = partial[k] + dw * m + w * dm;
        }
    }
    Point centre;
    for (int k = 0; k < 3; ++k) centre[static_cast<std::size_t>(k)] = 0.5 * (box.lo[k] + box.hi[k]);
    double meanValue = cornerBound(centre);
    for (int k = 0; k < 3; ++k) meanValue += magnitude(partial[k]) * 0.5 * (box.hi[k] - box.lo[k]);
    return std::min(direct, meanValue);
}

// The same for ∂noise/∂x: Σ_c max_g |w_c g_x + ∂_x w_c (g · (x − c))| (the gradient set is closed
// under negation, so choosing each corner's best gradient attains the sum).
double partialBound(const Box& box) {
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
        Range weight1d[3], slope1d[3], offset[3];
        for (int k = 0; k < 3; ++k) {
            const int b = (c >> k) & 1;
            const Range f{fade(box.lo[k]), fade(box.hi[k])};
            weight1d[k] = b ? f : Range{1 - f.hi, 1 - f.lo};
            const Range s{fadeDerivative(box.lo[k]), fadeDerivative(box.hi[k])};
            slope1d[k] = b ? s : scaled(-1, s);
            offset[k] = {box.lo[k] - b, box.hi[k] - b};
        }
        const Range w = weight1d[0] * weight1d[1] * weight1d[2];
        const Range dw = slope1d[0] * weight1d[1] * weight1d[2];
        double best = 0;
        for (const auto& g : kGradients) {
            const Range dot = scaled(g[0], offset[0]) + scaled(g[1], offset[1]) + scaled(g[2], offset[2]);
            best = std::max(best, magnitude(scaled(g[0], w) + dw * dot));
        }
        sum += best;
    }
    return sum;
}
double partialAt(const Point& p) { return partialBound({p, p}); }

// Branch and bound over [0, ½]³ (the functions are symmetric under x_k ↦ 1 − x_k, so this covers the
// cell): true when bound(box) ≤ target on boxes covering the region kept by `keep`; fails as soon as
// a box centre exceeds the target. `boxes` counts the boxes examined.
template <typename Bound, typename Value, typename Keep>
bool provesAtMost(double target, Bound bound, Value value, Keep keep, long& boxes) {
    std::vector<Box> stack{{{0, 0, 0}, {0.5, 0.5, 0.5}}};
    boxes = 0;
    while (!stack.empty()) {
        const Box b = stack.back();
        stack.pop_back();
        ++boxes;
        if (!keep(b) || bound(b) <= target) continue;
        Point centre;
        for (std::size_t k = 0; k < 3; ++k) centre[k] = 0.5 * (b.lo[k] + b.hi[k]);
        if (value(centre) > target) return false;
        std::size_t axis = 0;
        for (std::size_t k = 1; k < 3; ++k)
            if (b.hi[k] - b.lo[k] > b.hi[axis] - b.lo[axis]) axis = k;
        Box low = b, high = b;
        low.hi[axis] = high.lo[axis] = centre[axis];
        stack.push_back(low);
        stack.push_back(high);
    }
    return true;
}

// cornerBound is also symmetric under permuting the axes: boxes with no point x ≤ y ≤ z can go.
bool holdsOrderedPoint(const Box& b) { return b.lo[0] <= b.hi[1] && b.lo[1] <= b.hi[2]; }
// partialBound (for ∂/∂x) is symmetric under swapping y and z.
bool holdsYBelowZ(const Box& b) { return b.lo[1] <= b.hi[2]; }

template <typename F>
std::pair<double, Point> denseMaximum(F f, int steps) {
    double best = -1;
    Point at{};
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j)
            for (int k = 0; k <= steps; ++k) {
                const Point p{0.5 * i / steps, 0.5 * j / steps, 0.5 * k / steps};
                const double v = f(p);
                if (v > best) best = v, at = p;
            }
    return {best, at};
}

TEST(PerlinBounds, BranchAndBoundProvesTheNoiseBound) {
    // The maximum is 1.0363538…; proving 1.03636 leaves the constant 1.0364 a margin of 4·10⁻⁵ for
    // the evaluator's rounding (~10⁻¹⁵) and the bound computation's own (~10⁻¹⁵).
    long boxes = 0;
    EXPECT_TRUE(provesAtMost(1.03636, cornerBoundOver, cornerBound, holdsOrderedPoint, boxes));
    EXPECT_LT(1.03636, kPerlinNoiseBound);
    RecordProperty("boxes", static_cast<int>(boxes));
    // And it is tight: a slightly lower target is refuted by a box centre.
    EXPECT_FALSE(provesAtMost(1.03635, cornerBoundOver, cornerBound, holdsOrderedPoint, boxes));
}

TEST(PerlinBounds, DenseMaximumMatchesTheConstant) {
    const auto [best, at] = denseMaximum(cornerBound, 120);
    EXPECT_LE(best, kPerlinNoiseBound);
    EXPECT_GT(best, kPerlinNoiseBound - 2e-4) << "near (" << at[0] << ", " << at[1] << ", " << at[2] << ")";
}

TEST(PerlinBounds, NoiseSamplesStayWithinTheBound) {
    // 10⁶ samples over several periods of the permutation (256 cells), plus cell-centre-like points.
    std::mt19937_64 rng(2002);
    std::uniform_real_distribution<double> coordinate(-600.0, 600.0);
    double largest = 0, steepest = 0, steepestPartial = 0;
    for (int i = 0; i < 1'000'000; ++i) {
        const double x = coordinate(rng), y = coordinate(rng), z = coordinate(rng);
        largest = std::max(largest, std::abs(perlinNoise(x, y, z)));
        if (i % 10 == 0) {
            const auto g = perlinNoiseGradient(x, y, z);
            steepest = std::max(steepest, std::hypot(g[0], g[1], g[2]));
            steepestPartial = std::max({steepestPartial, std::abs(g[0]), std::abs(g[1]), std::abs(g[2])});
        }
    }
    EXPECT_LE(largest, kPerlinNoiseBound);
    EXPECT_GT(largest, 0.9);  // the bound is not idle: the real noise comes close
    EXPECT_LE(steepestPartial, kPerlinPartialBound);
    EXPECT_LE(steepest, kPerlinGradientBound);
    RecordProperty("largest", std::to_string(largest));
}

TEST(PerlinBounds, HugeAndNonFiniteArgumentsAreDefined) {
    // Valid parameters reach cells beyond ±2⁶³ (frequency 1000 · lacunarity 8¹⁵ · a coordinate of 10⁶);
    // converting those to an integer cell was undefined behaviour (caught by UBSan).
    EXPECT_LE(std::abs(perlinNoise(3.5e22, -2.5e19, 1e300)), kPerlinNoiseBound);
    EXPECT_TRUE(std::isnan(perlinNoise(INFINITY, 0.5, 0.5)));
    EXPECT_TRUE(std::isnan(perlinNoise(0.5, std::nan(""), 0.5)));
    // Wrapping in floating point keeps the cells of ordinary coordinates (period 256).
    EXPECT_EQ(perlinNoise(3.14 + 256 * 1024, 42.5 - 256 * 7, 7.25), perlinNoise(3.14 + 256 * 1024 - 256 * 1024, 42.5, 7.25));
}

TEST(PerlinBounds, BranchAndBoundProvesThePartialDerivativeBound) {
    long boxes = 0;
    EXPECT_TRUE(provesAtMost(kPerlinPartialBound, partialBound, partialAt, holdsYBelowZ, boxes));
    const auto [best, at] = denseMaximum(partialAt, 40);
    EXPECT_NEAR(best, 3.75, 1e-12) << "at the cell centre";
    EXPECT_LE(best, kPerlinPartialBound);
    EXPECT_GE(kPerlinGradientBound, std::sqrt(3.0) * kPerlinPartialBound);
}

}  // namespace
}  // namespace relevo
