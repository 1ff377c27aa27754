// Pattern node types (core/nodes/node_groups.h): checker, bricks, hex_tiles, wave and
// gradient_texture, after Blender's textures of those names. Each formula is a template on double and
// Dual (core/nodes/alu_support.h), so tangent() is the derivative of the branch the value took: 0 for
// the piecewise-constant outputs (checker, tile ids, brick colours), the smooth part's elsewhere.
// GLSL twins: shaders/nodes/<type>.glsl.
#include "core/node_builders.h"
#include "core/nodes/alu_support.h"
#include "core/nodes/node_groups.h"

namespace relevo {

using namespace node_builders;
using namespace alu;

namespace {


constexpr double kSqrt3 = 1.7320508075688772;

ValueBounds scalarBounds(const Interval& x, double rate, double frequency) {
    ValueBounds o;
    o.type = PinType::Float;
    o[0] = x;
    o.rate = rate;
    o.frequency = frequency;
    return o;
}
// A colour a · (1 − t) + b · t for t anywhere in [0, 1], each channel (interval::mix bounds the formula).
ValueBounds colorMixBounds(const std::array<Interval, 3>& a, const std::array<Interval, 3>& b) {
    ValueBounds o;
    o.type = PinType::Vec3;
    for (std::size_t i = 0; i < 3; ++i) o.c[i] = interval::mix(a[i], b[i], unitInterval());
    return o;
}
std::array<Interval, 3> colorInterval(const Vec3d& c) { return {Interval::point(c[0]), Interval::point(c[1]), Interval::point(c[2])}; }
double largestDifference(const Vec3d& a, const Vec3d& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
template <typename T>
T lerp(T a, T b, T t) { return a * (1.0 - t) + b * t; }

// [SECTION] checker: 1 where ⌊x⌋ + ⌊y⌋ + ⌊z⌋ of p · scale is odd (Blender's parity), else 0.
double checkerFac(const V3<double>& v, double scale) {
    const double s = cellOf(v[0] * scale) + cellOf(v[1] * scale) + cellOf(v[2] * scale);
    return s - 2.0 * std::floor(s * 0.5) == 1.0 ? 1.0 : 0.0;
}

// [SECTION] bricks
struct BrickParams {
    double scale, mortarSize, mortarSmooth, brickWidth, rowHeight, offset;
    int offsetFrequency;
};
// fac (1 on a brick, 0 in the mortar, a smoothstep bevel of width mortar_smooth on the brick's edge)
// and the brick's tint in [0, 1] (a hash of its cell).
template <typename T>
T brickFac(const std::array<T, 2>& uv, const BrickParams& b, double& tint) {
    const T px = uv[0] * b.scale, py = uv[1] * b.scale;
    const double row = cellOf(val(py) / b.rowHeight);
    const bool shifted = b.offsetFrequency > 0 && row - b.offsetFrequency * std::floor(row / b.offsetFrequency) == 0.0;
    const double offset = shifted ? b.brickWidth * b.offset : 0.0;
    const double brick = cellOf((val(px) + offset) / b.brickWidth);
    tint = cellHash(brick, row);
    const T x = (px + offset) - b.brickWidth * brick;
    const T y = py - b.rowHeight * row;
    const T d = minOf(minOf(x, y), minOf(b.brickWidth - x, b.rowHeight - y));
    if (b.mortarSize + b.mortarSmooth > b.mortarSize) return smoothstepOf(b.mortarSize, b.mortarSize + b.mortarSmooth, d);
    return val(d) < b.mortarSize ? T(0.0) : T(1.0);
}

// [SECTION] hex_tiles: pointy-top hexagons of inradius ½ on the lattice of p = uv · scale.
template <typename T>
T hexEdgeDistance(const std::array<T, 2>& uv, double scale, double& id) {
    const T px = uv[0] * scale, py = uv[1] * scale;
    // The nearest centre among the two rectangular sub-lattices (1, √3) and (1, √3) + (½, √3/2).
    const double ai = cellOf(val(px)), aj = cellOf(val(py) / kSqrt3);
    const double bi = cellOf(val(px) - 0.5), bj = cellOf((val(py) - 0.5 * kSqrt3) / kSqrt3);
    const T ax = px - (ai + 0.5), ay = py - (aj + 0.5) * kSqrt3;
    const T bx = px - (bi + 1.0), by = py - (bj + 1.0) * kSqrt3;
    const bool pickA = val(ax) * val(ax) + val(ay) * val(ay) < val(bx) * val(bx) + val(by) * val(by);
    const T hx = pickA ? ax : bx, hy = pickA ? ay : by;
    id = pickA ? cellHash(2.0 * ai, 2.0 * aj) : cellHash(2.0 * bi + 1.0, 2.0 * bj + 1.0);
    const T x = absOf(hx), y = absOf(hy);
    return 0.5 - maxOf(x, x * 0.5 + y * (0.5 * kSqrt3));
}
template <typename T>
T hexFac(T distance, double gap, double bevel) {
    if (0.5 * gap + bevel > 0.5 * gap) return smoothstepOf(0.5 * gap, 0.5 * gap + bevel, distance);
    return val(distance) < 0.5 * gap ? T(0.0) : T(1.0);
}

// [SECTION] wave: Blender's Wave Texture without distortion.
struct WaveParams {
    int type, bandsDirection, ringsDirection, profile;
    double scale, phase;
};
template <typename T>
T waveArgument(const V3<T>& v, const WaveParams& w) {
    const T x = v[0] * w.scale, y = v[1] * w.scale, z = v[2] * w.scale;
    T n;
    if (w.type == 0) {
        if (w.bandsDirection == 0) n = x * 20.0;
        else if (w.bandsDirection == 1) n = y * 20.0;
        else if (w.bandsDirection == 2) n = z * 20.0;
        else n = (x + y + z) * 10.0;
    } else {
        T r2;
        if (w.ringsDirection == 0) r2 = y * y + z * z;
        else if (w.ringsDirection == 1) r2 = x * x + z * z;
        else if (w.ringsDirection == 2) r2 = x * x + y * y;
        else r2 = x * x + y * y + z * z;
        n = sqrtOf(r2) * 20.0;
    }
    return n + w.phase;
}
template <typename T>
T waveProfile(T n, int profile) {
    if (profile == 0) return 0.5 + 0.5 * sinOf(n - 0.5 * kPi);
    const T m = n / (2.0 * kPi);
    if (profile == 1) return m - floorOf(m);
    return absOf(m - floorOf(m + 0.5)) * 2.0;
}

// [SECTION] gradient_texture: Blender's Gradient Texture, saturated to [0, 1].
template <typename T>
T gradient(const V3<T>& v, int type) {
    const T x = v[0], y = v[1], z = v[2];
    T f;
    switch (type) {
        case 0: f = x; break;
        case 1: {
            const T r = maxOf(x, T(0.0));
            f = r * r;
            break;
        }
        case 2: {
            const T r = clampOf(x, 0.0, 1.0);
            const T t = r * r;
            f = 3.0 * t - 2.0 * t * r;
            break;
        }
        case 3: f = (x + y) * 0.5; break;
        case 4:
        case 5: {
            const T r = maxOf(0.999999 - sqrtOf(x * x + y * y + z * z), T(0.0));
            f = type == 5 ? r * r : r;
            break;
        }
        default: f = atan2Of(y, x) / (2.0 * kPi) + 0.5; break;
    }
    return clampOf(f, 0.0, 1.0);
}

}  // namespace

void addPatternNodes(std::vector<NodeDef>& lib) {
    {
        NodeDef d;
        d.type = "checker";
        d.title = "Checker texture";
        d.category = NodeCategory::Texture;
        d.description = "Blender's Checker Texture: alternating cells of vector · scale, color1 where ⌊x⌋ + ⌊y⌋ + ⌊z⌋ is odd";
        d.inputs = {fallback("vector", PinType::Vec3, InputDefault::Position, "Where to sample (unlinked: the object-space position)")};
        d.outputs = {colorOutput("color", "color1 or color2"), output("fac", PinType::Float, "1 in color1's cells, else 0")};
        d.params = {floatParam("scale", 5.0, -1e4, 1e4, "Cells per unit"), colorParam("color1", {0.8, 0.8, 0.8}, "First colour"),
                    colorParam("color2", {0.2, 0.2, 0.2}, "Second colour")};
        const InputHandle vec = inputHandle(d, "vector");
        const ParamHandle scale = paramHandle(d.params, "scale"), c1 = paramHandle(d.params, "color1"), c2 = paramHandle(d.params, "color2");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            const double f = checkerFac(vin(c, vec), num(c.params, scale));
            const Vec3d a = vec3Of(c.params, c1), b = vec3Of(c.params, c2);
            o[0] = f == 1.0 ? Value::vec3(a[0], a[1], a[2]) : Value::vec3(b[0], b[1], b[2]);
            o[1] = Value::scalar(f);
        };
        d.tangent = constantTangent;  // piecewise constant: 0 away from the cell faces
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds& v = in(c, vec);
            const double s = num(c.params, scale);
            bool oneCell = v.bounded();
            for (int i = 0; i < 3 && oneCell; ++i) {
                const Interval p = v[i] * Interval::point(s);  // the evaluator's v · scale
                oneCell = p.bounded() && cellOf(p.lo) == cellOf(p.hi);
            }
            const Vec3d a = vec3Of(c.params, c1), b = vec3Of(c.params, c2);
            if (oneCell) {
                const double f = checkerFac({v[0].lo, v[1].lo, v[2].lo}, s);
                o[0] = constantBounds(PinType::Vec3, f == 1.0 ? a : b);
                o[1] = constantBounds(PinType::Float, {f, 0.0, 0.0});
                return;
            }
            o[0] = constantBounds(PinType::Vec3, a);
            for (std::size_t i = 0; i < 3; ++i) o[0].c[i] = hullOf(a[i], b[i]);
            o[0].rate = largestDifference(a, b) > 0.0 ? kInf : 0.0;
            o[1] = scalarBounds(unitInterval(), kInf, rateProduct(std::abs(s), v.rate));
            o[0].frequency = o[1].frequency;
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d;
        d.type = "bricks";
        d.title = "Brick texture";
        d.category = NodeCategory::Texture;
        d.description =
            "Blender's Brick Texture over uv · scale: rows of bricks (every offset_frequency-th row shifted), fac 1 on a brick and 0 in "
            "the mortar with a smoothstep bevel of width mortar_smooth, and a colour per brick between color1 and color2";
        d.inputs = {fallback("uv", PinType::Vec2, InputDefault::Uv, "Where to sample (unlinked: the surface uv)")};
        d.outputs = {colorOutput("color", "The brick's colour, the mortar colour in the mortar"),
                     output("fac", PinType::Float, "Height: 1 on a brick, 0 in the mortar, smooth across the bevel")};
        d.params = {floatParam("scale", 5.0, 0.0, 1e4, "Scale of uv"),
                    floatParam("mortar_size", 0.02, 0.0, 0.5, "Mortar between bricks: each brick's edge band of this width"),
                    floatParam("mortar_smooth", 0.1, 0.0, 1.0, "Bevel: width of the smooth rise from mortar to brick (0: sharp)"),
                    floatParam("brick_width", 0.5, 0.01, 100.0, "Brick length"),
                    floatParam("row_height", 0.25, 0.01, 100.0, "Row height"),
                    floatParam("offset", 0.5, 0.0, 1.0, "Shift of the offset rows, in brick lengths"),
                    intParam("offset_frequency", 2, 0, 99, "Every this many rows one is shifted (0: none)"),
                    colorParam("color1", {0.6, 0.22, 0.12}, "First brick colour"),
                    colorParam("color2", {0.45, 0.15, 0.08}, "Second brick colour (each brick mixes the two by a random tint)"),
                    colorParam("mortar", {0.75, 0.72, 0.65}, "Mortar colour")};
        const InputHandle uvIn = inputHandle(d, "uv");
        const ParamHandle scale = paramHandle(d.params, "scale"), mortarSize = paramHandle(d.params, "mortar_size"),
                          mortarSmooth = paramHandle(d.params, "mortar_smooth"), width = paramHandle(d.params, "brick_width"),
                          height = paramHandle(d.params, "row_height"), offset = paramHandle(d.params, "offset"),
                          frequency = paramHandle(d.params, "offset_frequency"), c1 = paramHandle(d.params, "color1"),
                          c2 = paramHandle(d.params, "color2"), mortar = paramHandle(d.params, "mortar");
        auto read = [=](Params p) {
            return BrickParams{num(p, scale), num(p, mortarSize), num(p, mortarSmooth), num(p, width),
                               num(p, height), num(p, offset), intOf(p, frequency)};
        };
        // Colour = mortar · (1 − fac) + brick · fac, brick = color1 · (1 − tint) + color2 · tint.
        auto color = [=](auto fac, double tint, Params p, std::size_t i) {
            using T = decltype(fac);
            const double brick = lerp(vec3Of(p, c1)[i], vec3Of(p, c2)[i], tint);
            return lerp(T(vec3Of(p, mortar)[i]), T(brick), fac);
        };
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            double tint = 0.0;
            const double f = brickFac(std::array<double, 2>{in(c, uvIn)[0], in(c, uvIn)[1]}, read(c.params), tint);
            o[0] = Value::vec3(color(f, tint, c.params, 0), color(f, tint, c.params, 1), color(f, tint, c.params, 2));
            o[1] = Value::scalar(f);
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            const Value& uv = in(c.values, uvIn);
            for (std::size_t k = 0; k < c.count(); ++k) {
                const Value& duv = inputTangent(c, uvIn, k);
                double tint = 0.0;
                const Dual f = brickFac(std::array<Dual, 2>{Dual(uv[0], duv[0]), Dual(uv[1], duv[1])}, read(c.values.params), tint);
                o[k] = Value::vec3(color(f, tint, c.values.params, 0).d, color(f, tint, c.values.params, 1).d,
                                   color(f, tint, c.values.params, 2).d);
                o[c.count() + k] = Value::scalar(f.d);
            }
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds& uv = in(c, uvIn);
            const BrickParams b = read(c.params);
            const Vec3d m = vec3Of(c.params, mortar), a = vec3Of(c.params, c1), bb = vec3Of(c.params, c2);
            // Every brick colour is a mix of color1 and color2; the output a mix of that and the mortar.
            std::array<Interval, 3> bricks{};
            for (std::size_t i = 0; i < 3; ++i) bricks[i] = interval::mix(Interval::point(a[i]), Interval::point(bb[i]), unitInterval());
            o[0] = colorMixBounds(colorInterval(m), bricks);
            // d is 1-Lipschitz in p = uv · scale and continuous (0 on every joint), so fac is smooth
            // when there is a bevel; without one it jumps, and so does the colour without mortar.
            const double pRate = rateProduct(b.scale, uv.rate);
            const double facRate = b.mortarSmooth > 0.0 ? rateProduct(1.5 / b.mortarSmooth, pRate) : (pRate > 0.0 ? kInf : 0.0);
            const double spread = std::max(largestDifference(m, a), largestDifference(m, bb));
            o[0].rate = b.mortarSize > 0.0 ? rateProduct(spread, facRate) : (pRate > 0.0 ? kInf : 0.0);
            const double cellFrequency = rateProduct(b.scale / std::min(b.brickWidth, b.rowHeight), uv.rate);
            o[0].frequency = cellFrequency;
            o[1] = scalarBounds(unitInterval(), facRate, cellFrequency);
            if (!uv.bounded()) {  // NaN may come in and go out
                for (std::size_t i = 0; i < 3; ++i) o[0].c[i] = Interval::entire();
                o[1][0] = Interval::entire();
            }
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d;
        d.type = "hex_tiles";
        d.title = "Hexagonal tiles";
        d.category = NodeCategory::Texture;
        d.description =
            "Hexagonal tiles over uv · scale (pointy-top, one unit across the flats): fac 1 on a tile and 0 in the gaps with a "
            "smoothstep bevel, the distance to the tile's edge, and a random id per tile";
        d.inputs = {fallback("uv", PinType::Vec2, InputDefault::Uv, "Where to sample (unlinked: the surface uv)")};
        d.outputs = {output("fac", PinType::Float, "Height: 1 on a tile, 0 in the gaps, smooth across the bevel"),
                     output("distance", PinType::Float, "Distance to the tile's edge in scaled units (0 on the edge, ½ at the centre)"),
                     output("id", PinType::Float, "A random value in [0, 1] per tile")};
        d.params = {floatParam("scale", 5.0, 0.0, 1e4, "Tiles per unit of uv, across the flats"),
                    floatParam("gap", 0.05, 0.0, 1.0, "Width of the gap between tiles"),
                    floatParam("bevel", 0.1, 0.0, 1.0, "Width of the smooth rise from the gap to the tile (0: sharp)")};
        const InputHandle uvIn = inputHandle(d, "uv");
        const ParamHandle scale = paramHandle(d.params, "scale"), gap = paramHandle(d.params, "gap"), bevel = paramHandle(d.params, "bevel");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            double id = 0.0;
            const double e = hexEdgeDistance(std::array<double, 2>{in(c, uvIn)[0], in(c, uvIn)[1]}, num(c.params, scale), id);
            o[0] = Value::scalar(hexFac(e, num(c.params, gap), num(c.params, bevel)));
            o[1] = Value::scalar(e);
            o[2] = Value::scalar(id);
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            const Value& uv = in(c.values, uvIn);
            for (std::size_t k = 0; k < c.count(); ++k) {
                const Value& duv = inputTangent(c, uvIn, k);
                double id = 0.0;
                const Dual e = hexEdgeDistance(std::array<Dual, 2>{Dual(uv[0], duv[0]), Dual(uv[1], duv[1])},
                                               num(c.values.params, scale), id);
                o[k] = Value::scalar(hexFac(e, num(c.values.params, gap), num(c.values.params, bevel)).d);
                o[c.count() + k] = Value::scalar(e.d);
                // the id (output 2) is constant per tile: 0
            }
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds& uv = in(c, uvIn);
            const double s = num(c.params, scale), b = num(c.params, bevel);
            const double pRate = rateProduct(s, uv.rate), frequency = pRate;
            if (!uv.bounded()) {
                o[0] = o[1] = o[2] = scalarBounds(Interval::entire(), kInf, frequency);
                return;
            }
            // The distance is in [0, ½] up to the rounding of p − centre (a few ulps of |p|).
            const double slack = 64.0 * std::numeric_limits<double>::epsilon() * (1.0 + uv.magnitude() * s);
            o[0] = scalarBounds(unitInterval(), b > 0.0 ? rateProduct(1.5 / b, pRate) : (pRate > 0.0 ? kInf : 0.0), frequency);
            o[1] = scalarBounds({-slack, 0.5 + slack}, pRate, frequency);
            o[2] = scalarBounds(unitInterval(), pRate > 0.0 ? kInf : 0.0, frequency);
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d;
        d.type = "wave";
        d.title = "Wave texture";
        d.category = NodeCategory::Texture;
        d.description = "Blender's Wave Texture (no distortion): bands or rings of vector · scale with a sine, saw or triangle profile";
        d.inputs = {fallback("vector", PinType::Vec3, InputDefault::Position, "Where to sample (unlinked: the object-space position)")};
        d.outputs = {output("fac", PinType::Float, "Wave value in [0, 1]")};
        d.params = {enumParam("wave_type", 0, {"bands", "rings"}, "Straight bands or concentric rings"),
                    enumParam("bands_direction", 0, {"x", "y", "z", "diagonal"}, "Bands: the axis they advance along"),
                    enumParam("rings_direction", 3, {"x", "y", "z", "spherical"}, "Rings: the axis they circle (spherical: shells)"),
                    enumParam("wave_profile", 0, {"sine", "saw", "triangle"}, "Profile of one wave"),
                    floatParam("scale", 5.0, -1e4, 1e4, "Scale of the vector"),
                    floatParam("phase_offset", 0.0, -1e4, 1e4, "Added to the wave's argument (2π: one period)")};
        const InputHandle vec = inputHandle(d, "vector");
        const ParamHandle type = paramHandle(d.params, "wave_type"), bands = paramHandle(d.params, "bands_direction"),
                          rings = paramHandle(d.params, "rings_direction"), profile = paramHandle(d.params, "wave_profile"),
                          scale = paramHandle(d.params, "scale"), phase = paramHandle(d.params, "phase_offset");
        auto read = [=](Params p) {
            return WaveParams{intOf(p, type), intOf(p, bands), intOf(p, rings), intOf(p, profile), num(p, scale), num(p, phase)};
        };
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            const WaveParams w = read(c.params);
            o[0] = Value::scalar(waveProfile(waveArgument(vin(c, vec), w), w.profile));
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            const WaveParams w = read(c.values.params);
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(waveProfile(waveArgument(vin(c, vec, k), w), w.profile).d);
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds& v = in(c, vec);
            const WaveParams w = read(c.params);
            // The argument n, in the evaluator's operation order.
            const Interval s = Interval::point(w.scale);
            const Interval x = v[0] * s, y = v[1] * s, z = v[2] * s;
            Interval n;
            double slope = 20.0;  // |∇n| per unit of vector · scale
            if (w.type == 0) {
                if (w.bandsDirection == 0) n = x * Interval::point(20.0);
                else if (w.bandsDirection == 1) n = y * Interval::point(20.0);
                else if (w.bandsDirection == 2) n = z * Interval::point(20.0);
                else {
                    n = (x + y + z) * Interval::point(10.0);
                    slope = 10.0 * kSqrt3;
                }
            } else {
                auto sq = [](const Interval& a) { return interval::square(a); };
                Interval r2;
                if (w.ringsDirection == 0) r2 = sq(y) + sq(z);
                else if (w.ringsDirection == 1) r2 = sq(x) + sq(z);
                else if (w.ringsDirection == 2) r2 = sq(x) + sq(y);
                else r2 = sq(x) + sq(y) + sq(z);
                n = r2.bounded() ? Interval{std::sqrt(std::max(r2.lo, 0.0)), std::sqrt(r2.hi)} * Interval::point(20.0) : Interval::entire();
            }
            n = n + Interval::point(w.phase);
            const double nRate = rateProduct(slope * std::abs(w.scale), v.rate);
            Interval f = unitInterval();
            double rate = 0.0;
            if (w.profile == 0) {
                if (n.bounded()) {
                    const Interval sine = interval::intersect(interval::sin(n - Interval::point(0.5 * kPi)), {-1.0, 1.0});
                    f = interval::intersect(Interval::point(0.5) + Interval::point(0.5) * sine, unitInterval());
                }
                rate = 0.5 * nRate;
            } else if (w.profile == 1) {
                const Interval m = n.bounded() ? n / Interval::point(2.0 * kPi) : Interval::entire();
                const bool jump = crossesInteger(m);
                if (!jump) f = interval::intersect(widen(Interval{m.lo - std::floor(m.lo), m.hi - std::floor(m.lo)}, 0.0, 2), unitInterval());
                rate = jump && nRate > 0.0 ? kInf : nRate / (2.0 * kPi);
            } else {
                rate = nRate / kPi;
            }
            o[0] = scalarBounds(v.bounded() ? f : Interval::entire(), rate, v.frequency + nRate / (2.0 * kPi));
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d;
        d.type = "gradient_texture";
        d.title = "Gradient texture";
        d.category = NodeCategory::Texture;
        d.description = "Blender's Gradient Texture: a ramp of the vector (linear, quadratic, easing, diagonal, spherical, "
                        "quadratic sphere or radial), clamped to [0, 1]";
        d.inputs = {fallback("vector", PinType::Vec3, InputDefault::Position, "Where to sample (unlinked: the object-space position)")};
        d.outputs = {output("fac", PinType::Float, "Gradient value in [0, 1]")};
        d.params = {enumParam("gradient_type", 0, {"linear", "quadratic", "easing", "diagonal", "spherical", "quadratic_sphere", "radial"},
                              "Shape of the ramp: x; max(x, 0)²; 3x² − 2x³; (x + y) / 2; 1 − |v|; (1 − |v|)²; the angle about z")};
        const InputHandle vec = inputHandle(d, "vector");
        const ParamHandle type = paramHandle(d.params, "gradient_type");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(gradient(vin(c, vec), intOf(c.params, type))); };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(gradient(vin(c, vec, k), intOf(c.values.params, type)).d);
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            const ValueBounds& v = in(c, vec);
            const int t = intOf(c.params, type);
            Interval f = unitInterval();
            double slope = kInf;
            if (t <= 2) {  // non-decreasing in x alone
                f = monotoneBounds(v[0], [t](double x) { return gradient(V3<double>{x, 0.0, 0.0}, t); }, t == 2 ? 4 : 0, unitInterval());
                if (!f.bounded()) f = unitInterval();
                slope = t == 0 ? 1.0 : t == 1 ? 2.0 : 1.5;
            } else if (t == 3) {
                const Interval s = (v[0] + v[1]) * Interval::point(0.5);
                f = s.bounded() ? interval::clamp(s, 0.0, 1.0) : unitInterval();
                slope = std::sqrt(0.5);
            } else if (t <= 5) {  // non-increasing in |v| (√ is correctly rounded: |v| is within the roots of the ends)
                const Interval r2 = interval::square(v[0]) + interval::square(v[1]) + interval::square(v[2]);
                auto ofLength = [t](double l) {
                    const double r = std::max(0.999999 - l, 0.0);
                    return std::min(std::max(t == 5 ? r * r : r, 0.0), 1.0);
                };
                if (r2.bounded()) f = monotoneBounds(Interval{std::sqrt(std::max(r2.lo, 0.0)), std::sqrt(r2.hi)}, ofLength, 0, unitInterval());
                slope = t == 4 ? 1.0 : 2.0;
            }
            o[0] = scalarBounds(v.bounded() ? f : Interval::entire(), t == 6 ? (v.rate > 0.0 ? kInf : 0.0) : rateProduct(slope, v.rate), v.frequency);
        };
        lib.push_back(std::move(d));
    }
}

}  // namespace relevo
