// The node library: every node type Relevo knows, as data plus its double-precision reference behaviour.
#include <algorithm>
#include <cmath>

#include "core/bounds_rules.h"
#include "core/image.h"
#include "core/node_builders.h"
#include "core/node_def.h"
#include "core/nodes/node_groups.h"
#include "core/noise_bounds.h"
#include "core/noise_functions.h"

namespace relevo {
namespace {

using namespace node_builders;


// Every input with a constant fallback gets a parameter of its name that holds its inline value (what
// the editor shows on the node while the input is unlinked; a preset's "params" store it). Generic
// inputs keep three components and read as many as their resolved type has.
void addInputValueParams(NodeDef& d) {
    for (PinDef& pin : d.inputs) {
        if (pin.fallback != InputDefault::Constant) continue;
        ParamDef p;
        p.name = pin.name;
        p.inputValue = true;
        p.description = "Value of the input '" + pin.name + "' while it is unlinked";
        const auto& c = pin.constant;
        switch (pin.type) {
            case PinType::Float: p.type = ParamType::Float; p.defaultValue = ParamValue::makeFloat(c[0]); break;
            case PinType::Vec2: p.type = ParamType::Vec2; p.defaultValue = ParamValue::makeVec2(c[0], c[1]); break;
            case PinType::Vec3:
            case PinType::Generic: p.type = ParamType::Vec3; p.defaultValue = ParamValue::makeVec3(c[0], c[1], c[2]); break;
        }
        p.min = -1e6;
        p.max = 1e6;
        if (pin.color) {
            p.type = ParamType::Color;
            p.defaultValue = ParamValue::makeColor(c[0], c[1], c[2]);
            p.min = 0.0;
            p.max = 1.0;
        }
        pin.valueParam = static_cast<int>(d.params.size());
        d.params.push_back(std::move(p));
    }
}

// [SECTION] The library
std::vector<NodeDef> buildLibrary() {
    std::vector<NodeDef> lib;

    // Inputs
    lib.push_back(surfacePointNode("position", "Position", "Undisplaced object-space surface point",
                             output("out", PinType::Vec3, "Object-space position"),
                             [](const NodeEvalContext& c, std::span<Value> o) {
                                 o[0] = Value::vec3(c.point.position[0], c.point.position[1], c.point.position[2]);
                             },
                             [](const NodeTangentContext& c, std::span<Value> o) {
                                 for (std::size_t k = 0; k < c.count(); ++k) {
                                     const auto& d = c.tangents[k].position;
                                     o[k] = Value::vec3(d[0], d[1], d[2]);
                                 }
                             },
                             [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                 o[0] = surfaceInputBounds(PinType::Vec3, c.domain.position.data(), 1.0);
                             }));
    lib.push_back(surfacePointNode("uv", "UV", "Surface parameter (u, v) in [0, 1]²",
                             output("out", PinType::Vec2, "Surface uv"),
                             [](const NodeEvalContext& c, std::span<Value> o) {
                                 o[0] = Value::vec2(c.point.uv[0], c.point.uv[1]);
                             },
                             [](const NodeTangentContext& c, std::span<Value> o) {
                                 for (std::size_t k = 0; k < c.count(); ++k)
                                     o[k] = Value::vec2(c.tangents[k].uv[0], c.tangents[k].uv[1]);
                             },
                             [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                 o[0] = surfaceInputBounds(PinType::Vec2, c.domain.uv.data(), c.domain.uvRate);
                             }));
    lib.push_back(surfacePointNode("normal", "Normal", "Undisplaced object-space unit normal",
                             output("out", PinType::Vec3, "Object-space normal"),
                             [](const NodeEvalContext& c, std::span<Value> o) {
                                 o[0] = Value::vec3(c.point.normal[0], c.point.normal[1], c.point.normal[2]);
                             },
                             [](const NodeTangentContext& c, std::span<Value> o) {
                                 for (std::size_t k = 0; k < c.count(); ++k) {
                                     const auto& d = c.tangents[k].normal;
                                     o[k] = Value::vec3(d[0], d[1], d[2]);
                                 }
                             },
                             [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                 o[0] = surfaceInputBounds(PinType::Vec3, c.domain.normal.data(), c.domain.normalRate);
                             }));
    lib.push_back(sourceNode("constant", "Constant", "A constant number",
                             output("out", PinType::Float, "The value"),
                             {floatParam("value", 0.0, -1e6, 1e6, "The constant")},
                             [](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(num(c, 0)); },
                             constantTangent,
                             [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                 o[0] = constantBounds(PinType::Float, {num(c, 0), 0, 0});
                             }));
    lib.push_back(sourceNode("constant_vec3", "Constant vector", "A constant vector or colour",
                             output("out", PinType::Vec3, "The value"),
                             {vec3Param("value", {0, 0, 0}, -1e6, 1e6, "The constant")},
                             [](const NodeEvalContext& c, std::span<Value> o) {
                                 const Vec3d v = vec3Of(c.params[0]);
                                 o[0] = Value::vec3(v[0], v[1], v[2]);
                             },
                             constantTangent,
                             [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                 o[0] = constantBounds(PinType::Vec3, vec3Of(c.params[0]));
                             }));
    lib.push_back(sourceNode("color", "Colour", "A constant colour, for the base colour",
                             output("out", PinType::Vec3, "Linear RGB"),
                             {colorParam("value", {0.8, 0.8, 0.8}, "The colour")},
                             [](const NodeEvalContext& c, std::span<Value> o) {
                                 const Vec3d v = vec3Of(c.params[0]);
                                 o[0] = Value::vec3(v[0], v[1], v[2]);
                             },
                             constantTangent,
                             [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                 o[0] = constantBounds(PinType::Vec3, vec3Of(c.params[0]));
                             }));
    lib.push_back(sourceNode(
        "parameter", "Exposed parameter", "A named number exposed to the material's users (a uniform on export)",
        output("out", PinType::Float, "The parameter's value"),
        {stringParam("name", "parameter", 64, "Display name (never used as a GLSL identifier)"),
         floatParam("value", 0.5, -1e6, 1e6, "Current value"),
         floatParam("min", 0.0, -1e6, 1e6, "Smallest value the user may set"),
         floatParam("max", 1.0, -1e6, 1e6, "Largest value the user may set")},
        [](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(num(c, 1)); },
        constantTangent,
        // The current value: the bounds are of this material, not of every value a user may set.
        [](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = constantBounds(PinType::Float, {num(c, 1), 0, 0}); }));
    lib.back().checkParams = [](std::span<const ParamValue> p, std::vector<std::string>& problems) {
        const double value = p[1].number[0], min = p[2].number[0], max = p[3].number[0];
        if (min > max) problems.push_back("parameter's min (" + formatNumber(min) + ") is above its max (" + formatNumber(max) + ")");
        if (value < min || value > max)
            problems.push_back("parameter's value " + formatNumber(value) + " is outside [min, max]");
    };

    // Noise
    lib.push_back(noiseNode("noise", "Perlin noise", "Perlin's improved noise: amplitude · noise(frequency · p + offset)",
                            {floatParam("frequency", 1.0, 0.0, 1000.0, "Scale applied to p"),
                             floatParam("amplitude", 1.0, -100.0, 100.0, "Scale applied to the result"),
                             vec3Param("offset", {0, 0, 0}, -1e4, 1e4, "Shift applied after the frequency")},
                            [](const NodeEvalContext& c, std::span<Value> o) {
                                o[0] = Value::scalar(noiseAt(vec3Of(in(c, 0)), num(c, 0), num(c, 1), vec3Of(c.params[2])));
                            },
                            gradientTangent([](const NodeEvalContext& c) {
                                return noiseAtGradient(vec3Of(in(c, 0)), num(c, 0), num(c, 1), vec3Of(c.params[2]));
                            }),
                            [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                o[0] = noiseBounds(in(c, 0), num(c, 0), num(c, 1), vec3Of(c.params[2]));
                            }));
    lib.push_back(fractalNode(noiseNode("fbm", "Fractal noise (fBm)", "Sum of noise octaves: Σ amplitude·gainⁱ · noise(frequency·lacunarityⁱ · p)",
                            fractalParamDefs(1.0, 1.0, 4),
                            [](const NodeEvalContext& c, std::span<Value> o) {
                                o[0] = Value::scalar(fbm(vec3Of(in(c, 0)), fractalParams(c)));
                            },
                            gradientTangent([](const NodeEvalContext& c) { return fbmGradient(vec3Of(in(c, 0)), fractalParams(c)); }),
                            [](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = fbmBounds(in(c, 0), fractalParams(c)); })));
    lib.push_back(fractalNode(noiseNode("turbulence", "Turbulence", "Sum of absolute noise octaves: Σ amplitude·gainⁱ · |noise(frequency·lacunarityⁱ · p)|",
                            fractalParamDefs(1.0, 1.0, 4),
                            [](const NodeEvalContext& c, std::span<Value> o) {
                                o[0] = Value::scalar(turbulence(vec3Of(in(c, 0)), fractalParams(c)));
                            },
                            gradientTangent([](const NodeEvalContext& c) {
                                return turbulenceGradient(vec3Of(in(c, 0)), fractalParams(c));
                            }),
                            [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                o[0] = turbulenceBounds(in(c, 0), fractalParams(c));
                            })));
    {
        std::vector<ParamDef> params = fractalParamDefs(2.0, 0.5, 8);
        params.push_back(floatParam("offset", 1.0, 0.0, 4.0, "Ridge offset: n = (offset − |noise|)²"));
        lib.push_back(fractalNode(noiseNode("ridged_multifractal", "Ridged multifractal",
                                "Musgrave's ridged multifractal as in the thesis's ridgedmf: sharp ridges, each octave weighted by the previous",
                                std::move(params), [](const NodeEvalContext& c, std::span<Value> o) {
                                    o[0] = Value::scalar(ridgedMultifractal(vec3Of(in(c, 0)), fractalParams(c), num(c, 5)));
                                },
                                gradientTangent([](const NodeEvalContext& c) {
                                    return ridgedMultifractalGradient(vec3Of(in(c, 0)), fractalParams(c), num(c, 5));
                                }),
                                [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                    o[0] = ridgedMultifractalBounds(in(c, 0), fractalParams(c), num(c, 5));
                                })));
    }
    {
        NodeDef d;
        d.type = "stripes";
        d.title = "Stripes";
        d.category = NodeCategory::Noise;
        d.description = "Smooth stripes: t = ½ + ½ sin(2π · frequency · x), out = t² − ½";
        d.inputs = {constantFallback("x", PinType::Float, {0, 0, 0}, "Coordinate across the stripes")};
        d.outputs = {output("out", PinType::Float, "Stripe value in [−½, ½]")};
        d.params = {floatParam("frequency", 1.0, 0.0, 1000.0, "Stripes per unit of x")};
        d.evaluate = [](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(stripes(in(c, 0)[0], num(c, 0))); };
        d.tangent = [](const NodeTangentContext& c, std::span<Value> o) {
            const double slope = stripesDerivative(in(c.values, 0)[0], num(c.values, 0));
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(slope * c.inputTangent(0, k)[0]);
        };
        d.bounds = [](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = stripesBounds(in(c, 0), num(c, 0)); };
        lib.push_back(std::move(d));
    }

    // Math
    lib.push_back(binaryMath("add", "Add", "a + b", [](double a, double b) { return a + b; },
                             [](double, double, double da, double db) { return da + db; }, addBounds));
    lib.push_back(binaryMath("subtract", "Subtract", "a − b", [](double a, double b) { return a - b; },
                             [](double, double, double da, double db) { return da - db; }, subtractBounds));
    lib.push_back(binaryMath("multiply", "Multiply", "a · b", [](double a, double b) { return a * b; },
                             [](double a, double b, double da, double db) { return da * b + a * db; }, multiplyBounds, 1.0));
    lib.push_back(binaryMath("divide", "Divide", "a / b (IEEE: division by zero gives ±inf)", [](double a, double b) { return a / b; },
                             [](double a, double b, double da, double db) { return (da * b - a * db) / (b * b); }, divideBounds, 1.0));
    lib.push_back(binaryMath("min", "Minimum", "min(a, b)", [](double a, double b) { return std::min(a, b); },
                             // At a = b the derivative is a's (the GLSL twin makes the same choice).
                             [](double a, double b, double da, double db) { return a <= b ? da : db; }, minBounds));
    lib.push_back(binaryMath("max", "Maximum", "max(a, b)", [](double a, double b) { return std::max(a, b); },
                             [](double a, double b, double da, double db) { return a >= b ? da : db; }, maxBounds));
    {
        NodeDef d;
        d.type = "mix";
        d.title = "Mix";
        d.category = NodeCategory::Math;
        d.description = "Linear blend: a · (1 − t) + b · t";
        d.inputs = {genericIn("a", "Value at t = 0"), genericIn("b", "Value at t = 1", 1.0), genericIn("t", "Blend factor", 0.5)};
        d.outputs = {genericOut()};
        d.evaluate = componentwise([](const NodeEvalContext& c, int i) {
            return in(c, 0)[i] * (1.0 - in(c, 2)[i]) + in(c, 1)[i] * in(c, 2)[i];
        });
        d.tangent = componentwiseTangent([](const NodeTangentContext& c, int i, std::size_t k) {
            const double a = in(c.values, 0)[i], b = in(c.values, 1)[i], t = in(c.values, 2)[i];
            return c.inputTangent(0, k)[i] * (1.0 - t) + c.inputTangent(1, k)[i] * t + (b - a) * c.inputTangent(2, k)[i];
        });
        d.bounds = [](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = mixBounds(in(c, 0), in(c, 1), in(c, 2)); };
        lib.push_back(std::move(d));
    }
    lib.push_back(unaryMath("clamp", "Clamp", "min(max(x, min), max)",
                            {floatParam("min", 0.0, -1e6, 1e6, "Lower bound"), floatParam("max", 1.0, -1e6, 1e6, "Upper bound")},
                            [](double x, const NodeEvalContext& c) { return std::min(std::max(x, num(c, 0)), num(c, 1)); },
                            // min(max(x, lo), hi) by the min and max rules: x' where x ≥ lo and max(x, lo) ≤ hi.
                            [](double x, double dx, const NodeEvalContext& c) {
                                return x >= num(c, 0) && std::max(x, num(c, 0)) <= num(c, 1) ? dx : 0.0;
                            },
                            [](const ValueBounds& x, const NodeBoundsContext& c) { return clampBounds(x, num(c, 0), num(c, 1)); }));
    lib.push_back(unaryMath("abs", "Absolute", "|x|", {}, [](double x, const NodeEvalContext&) { return std::abs(x); },
                            [](double x, double dx, const NodeEvalContext&) { return signOf(x) * dx; }, [](const ValueBounds& x, const NodeBoundsContext&) { return absBounds(x); }));
    lib.push_back(unaryMath("pow", "Power", "max(x, 0) ^ exponent (negative bases are clamped to 0, as GLSL leaves them undefined)",
                            {floatParam("exponent", 2.0, 0.01, 64.0, "The power")},
                            [](double x, const NodeEvalContext& c) { return std::pow(std::max(x, 0.0), num(c, 0)); },
                            [](double x, double dx, const NodeEvalContext& c) {
                                return x > 0.0 ? num(c, 0) * std::pow(x, num(c, 0) - 1.0) * dx : 0.0;
                            },
                            [](const ValueBounds& x, const NodeBoundsContext& c) { return powBounds(x, num(c, 0)); }));
    lib.push_back(unaryMath("sin", "Sine", "sin(x), x in radians", {}, [](double x, const NodeEvalContext&) { return std::sin(x); },
                            [](double x, double dx, const NodeEvalContext&) { return std::cos(x) * dx; }, [](const ValueBounds& x, const NodeBoundsContext&) { return sinBounds(x); }));
    lib.push_back(unaryMath("remap", "Remap", "Maps [inMin, inMax] linearly onto [outMin, outMax] (no clamping)",
                            {floatParam("inMin", 0.0, -1e6, 1e6, "Input value mapped to outMin"),
                             floatParam("inMax", 1.0, -1e6, 1e6, "Input value mapped to outMax"),
                             floatParam("outMin", 0.0, -1e6, 1e6, "Output for inMin"),
                             floatParam("outMax", 1.0, -1e6, 1e6, "Output for inMax")},
                            [](double x, const NodeEvalContext& c) {
                                return num(c, 2) + (x - num(c, 0)) * (num(c, 3) - num(c, 2)) / (num(c, 1) - num(c, 0));
                            },
                            [](double, double dx, const NodeEvalContext& c) {
                                return dx * (num(c, 3) - num(c, 2)) / (num(c, 1) - num(c, 0));
                            },
                            [](const ValueBounds& x, const NodeBoundsContext& c) {
                                return remapBounds(x, num(c, 0), num(c, 1), num(c, 2), num(c, 3));
                            }));
    lib.back().checkParams = [](std::span<const ParamValue> p, std::vector<std::string>& problems) {
        if (p[0].number[0] == p[1].number[0])
            problems.push_back("remap needs inMin ≠ inMax (both are " + formatNumber(p[0].number[0]) + ")");
    };

    // Vector
    {
        NodeDef d;
        d.type = "split";
        d.title = "Split vector";
        d.category = NodeCategory::Vector;
        d.description = "The components of a vec3";
        d.inputs = {constantFallback("v", PinType::Vec3, {0, 0, 0}, "Vector to split")};
        d.outputs = {output("x", PinType::Float, "First component"), output("y", PinType::Float, "Second component"),
                     output("z", PinType::Float, "Third component")};
        d.evaluate = [](const NodeEvalContext& c, std::span<Value> o) {
            for (int i = 0; i < 3; ++i) o[static_cast<std::size_t>(i)] = Value::scalar(in(c, 0)[i]);
        };
        d.tangent = [](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t i = 0; i < 3; ++i)
                for (std::size_t k = 0; k < c.count(); ++k) o[i * c.count() + k] = Value::scalar(c.inputTangent(0, k)[int(i)]);
        };
        d.bounds = [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            for (int i = 0; i < 3; ++i) o[static_cast<std::size_t>(i)] = splitComponentBounds(in(c, 0), i);
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d;
        d.type = "combine";
        d.title = "Combine vector";
        d.category = NodeCategory::Vector;
        d.description = "A vec3 from three numbers";
        d.inputs = {constantFallback("x", PinType::Float, {0, 0, 0}, "First component"),
                    constantFallback("y", PinType::Float, {0, 0, 0}, "Second component"),
                    constantFallback("z", PinType::Float, {0, 0, 0}, "Third component")};
        d.outputs = {output("out", PinType::Vec3, "(x, y, z)")};
        d.evaluate = [](const NodeEvalContext& c, std::span<Value> o) {
            o[0] = Value::vec3(in(c, 0)[0], in(c, 1)[0], in(c, 2)[0]);
        };
        d.tangent = [](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k)
                o[k] = Value::vec3(c.inputTangent(0, k)[0], c.inputTangent(1, k)[0], c.inputTangent(2, k)[0]);
        };
        d.bounds = [](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = combineBounds(in(c, 0), in(c, 1), in(c, 2)); };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d;
        d.type = "transform";
        d.title = "Scale and translate";
        d.category = NodeCategory::Vector;
        d.description = "p · scale + translate: moves and stretches the space a noise is sampled in";
        d.inputs = {fallback("p", PinType::Vec3, InputDefault::Position, "Point (unlinked: the object-space position)")};
        d.outputs = {output("out", PinType::Vec3, "Transformed point")};
        d.params = {vec3Param("scale", {1, 1, 1}, -1e4, 1e4, "Per-axis scale"),
                    vec3Param("translate", {0, 0, 0}, -1e4, 1e4, "Offset added after scaling")};
        d.evaluate = [](const NodeEvalContext& c, std::span<Value> o) {
            const Value& p = in(c, 0);
            const Vec3d s = vec3Of(c.params[0]), t = vec3Of(c.params[1]);
            o[0] = Value::vec3(p[0] * s[0] + t[0], p[1] * s[1] + t[1], p[2] * s[2] + t[2]);
        };
        d.tangent = [](const NodeTangentContext& c, std::span<Value> o) {
            const Vec3d s = vec3Of(c.values.params[0]);
            for (std::size_t k = 0; k < c.count(); ++k) {
                const Value& dp = c.inputTangent(0, k);
                o[k] = Value::vec3(dp[0] * s[0], dp[1] * s[1], dp[2] * s[2]);
            }
        };
        d.bounds = [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = transformBounds(in(c, 0), vec3Of(c.params[0]), vec3Of(c.params[1]));
        };
        lib.push_back(std::move(d));
    }

    // Image
    {
        NodeDef d;
        d.type = "image_height";
        d.title = "Height map image";
        d.category = NodeCategory::Image;
        d.description = "A channel of an image file, sampled bilinearly and repeated over uv · tiling";
        d.inputs = {fallback("uv", PinType::Vec2, InputDefault::Uv, "Where to sample (unlinked: the surface uv)")};
        d.outputs = {output("out", PinType::Float, "Channel value in [0, 1]")};
        d.params = {stringParam("path", "", 1024, "Image file (relative paths are relative to the preset)"),
                    vec2Param("tiling", 1.0, 1.0, -1e4, 1e4, "Repeats of the image across u and v"),
                    enumParam("channel", 0, {"r", "g", "b", "a"}, "Which channel is the height")};
        d.readsImage = true;
        d.evaluate = [](const NodeEvalContext& c, std::span<Value> o) {
            const Value& uv = in(c, 0);
            const auto& tiling = c.params[1].number;
            o[0] = Value::scalar(c.image ? c.image->sample(uv[0] * tiling[0], uv[1] * tiling[1], c.params[2].asInt()) : 0.0);
        };
        // The derivative of the bilinear filter sample() uses (core/image.h: which side at texel centres).
        d.tangent = [](const NodeTangentContext& c, std::span<Value> o) {
            if (!c.values.image) return;
            const Value& uv = in(c.values, 0);
            const auto& tiling = c.values.params[1].number;
            const auto g = c.values.image->sampleGradient(uv[0] * tiling[0], uv[1] * tiling[1], c.values.params[2].asInt());
            for (std::size_t k = 0; k < c.count(); ++k) {
                const Value& duv = c.inputTangent(0, k);
                o[k] = Value::scalar(g[0] * tiling[0] * duv[0] + g[1] * tiling[1] * duv[1]);
            }
        };
        d.bounds = [](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = imageHeightBounds(in(c, 0), c.params[1].number, c.params[2].asInt(), c.image);
        };
        lib.push_back(std::move(d));
    }

    // Output
    {
        NodeDef d;
        d.type = std::string(kOutputNodeType);
        d.title = "Material output";
        d.category = NodeCategory::Output;
        d.description = "The material: displacement along the normal (times the height scale) and base colour";
        d.inputs = {required("displacement", PinType::Float, "Height above the surface, in object units"),
                    colorInput("base_color", {0.8, 0.8, 0.8}, "Albedo")};
        d.evaluate = [](const NodeEvalContext&, std::span<Value>) {};
        d.tangent = constantTangent;  // no outputs; Evaluator::evaluateJet reads its displacement input
        d.bounds = [](const NodeBoundsContext&, std::span<ValueBounds>) {};  // graphBounds reads its displacement
        lib.push_back(std::move(d));
    }

    addShapingNodes(lib);
    addVectorMathNodes(lib);
    addPatternNodes(lib);
    addColorNodes(lib);
    addGradientNoiseNodes(lib);
    addCellularNodes(lib);
    addRampNodes(lib);

    for (NodeDef& d : lib) addInputValueParams(d);
    std::sort(lib.begin(), lib.end(), [](const NodeDef& a, const NodeDef& b) { return a.type < b.type; });
    return lib;
}

int indexByName(const auto& items, std::string_view name) {
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name) return static_cast<int>(i);
    return -1;
}

}  // namespace

std::string_view categoryName(NodeCategory c) {
    switch (c) {
        case NodeCategory::Input: return "Input";
        case NodeCategory::Noise: return "Noise";
        case NodeCategory::Texture: return "Texture";
        case NodeCategory::Color: return "Color";
        case NodeCategory::Math: return "Math";
        case NodeCategory::Vector: return "Vector";
        case NodeCategory::Image: return "Image";
        case NodeCategory::Output: return "Output";
    }
    return "?";
}

int NodeDef::inputIndex(std::string_view name) const { return indexByName(inputs, name); }
int NodeDef::outputIndex(std::string_view name) const { return indexByName(outputs, name); }
int NodeDef::paramIndex(std::string_view name) const { return indexByName(params, name); }

const std::vector<NodeDef>& nodeLibrary() {
    static const std::vector<NodeDef> library = buildLibrary();
    return library;
}

const NodeDef* findNodeDef(std::string_view type) {
    const auto& lib = nodeLibrary();
    auto it = std::lower_bound(lib.begin(), lib.end(), type, [](const NodeDef& d, std::string_view t) { return d.type < t; });
    return it != lib.end() && it->type == type ? &*it : nullptr;
}

}  // namespace relevo
