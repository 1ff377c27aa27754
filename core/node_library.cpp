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
#include "core/numeric_guards.h"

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
    {
        std::vector<ParamDef> params = {floatParam("value", 0.0, -1e6, 1e6, "The constant")};
        const ParamHandle value = paramHandle(params, "value");
        lib.push_back(sourceNode("constant", "Constant", "A constant number", output("out", PinType::Float, "The value"),
                                 std::move(params),
                                 [value](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(num(c, value)); },
                                 constantTangent,
                                 [value](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                                     o[0] = constantBounds(PinType::Float, {num(c, value), 0, 0});
                                 }));
    }
    // constant_vec3 and color: a vec3 parameter "value" (a colour picker for color).
    auto constantVector = [](std::string type, std::string title, std::string description, PinDef out, ParamDef param) {
        std::vector<ParamDef> params = {std::move(param)};
        const ParamHandle value = paramHandle(params, "value");
        return sourceNode(std::move(type), std::move(title), std::move(description), std::move(out), std::move(params),
                          [value](const NodeEvalContext& c, std::span<Value> o) {
                              const Vec3d v = vec3Of(c, value);
                              o[0] = Value::vec3(v[0], v[1], v[2]);
                          },
                          constantTangent,
                          [value](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                              o[0] = constantBounds(PinType::Vec3, vec3Of(c, value));
                          });
    };
    lib.push_back(constantVector("constant_vec3", "Constant vector", "A constant vector or colour",
                                 output("out", PinType::Vec3, "The value"),
                                 vec3Param("value", {0, 0, 0}, -1e6, 1e6, "The constant")));
    lib.push_back(constantVector("color", "Colour", "A constant colour, for the base colour",
                                 colorOutput("out", "Linear RGB"), colorParam("value", {0.8, 0.8, 0.8}, "The colour")));
    {
        std::vector<ParamDef> params = {stringParam("name", "parameter", 64, "Display name (never used as a GLSL identifier)"),
                                        floatParam("value", 0.5, -1e6, 1e6, "Current value"),
                                        floatParam("min", 0.0, -1e6, 1e6, "Smallest value the user may set"),
                                        floatParam("max", 1.0, -1e6, 1e6, "Largest value the user may set")};
        const ParamHandle value = paramHandle(params, "value"), min = paramHandle(params, "min"), max = paramHandle(params, "max");
        lib.push_back(sourceNode(
            "parameter", "Exposed parameter", "A named number exposed to the material's users (a uniform on export)",
            output("out", PinType::Float, "The parameter's value"), std::move(params),
            [value](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(num(c, value)); }, constantTangent,
            // The current value: the bounds are of this material, not of every value a user may set.
            [value](const NodeBoundsContext& c, std::span<ValueBounds> o) {
                o[0] = constantBounds(PinType::Float, {num(c, value), 0, 0});
            }));
        lib.back().checkParams = [value, min, max](Params p, std::vector<std::string>& problems) {
            const double v = num(p, value), lo = num(p, min), hi = num(p, max);
            if (lo > hi) problems.push_back("parameter's min (" + formatNumber(lo) + ") is above its max (" + formatNumber(hi) + ")");
            if (v < lo || v > hi) problems.push_back("parameter's value " + formatNumber(v) + " is outside [min, max]");
        };
    }

    // Noise
    {
        NodeDef d = noiseNode("noise", "Perlin noise", "Perlin's improved noise: amplitude · noise(frequency · p + offset)",
                              {floatParam("frequency", 1.0, 0.0, 1000.0, "Scale applied to p"),
                               floatParam("amplitude", 1.0, -100.0, 100.0, "Scale applied to the result"),
                               vec3Param("offset", {0, 0, 0}, -1e4, 1e4, "Shift applied after the frequency")});
        const InputHandle p = inputHandle(d, "p");
        const ParamHandle frequency = paramHandle(d, "frequency"), amplitude = paramHandle(d, "amplitude"),
                          offset = paramHandle(d, "offset");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            o[0] = Value::scalar(noiseAt(vec3Of(in(c, p)), num(c, frequency), num(c, amplitude), vec3Of(c, offset)));
        };
        d.tangent = gradientTangent(p, [=](const NodeEvalContext& c) {
            return noiseAtGradient(vec3Of(in(c, p)), num(c, frequency), num(c, amplitude), vec3Of(c, offset));
        });
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = noiseBounds(in(c, p), num(c, frequency), num(c, amplitude), vec3Of(c, offset));
        };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = fractalNode(noiseNode("fbm", "Fractal noise (fBm)",
                                          "Sum of noise octaves: Σ amplitude·gainⁱ · noise(frequency·lacunarityⁱ · p)",
                                          fractalParamDefs(1.0, 1.0, 4)));
        const InputHandle p = inputHandle(d, "p");
        const FractalHandles f(d.params);
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::scalar(fbm(vec3Of(in(c, p)), f.read(c))); };
        d.tangent = gradientTangent(p, [=](const NodeEvalContext& c) { return fbmGradient(vec3Of(in(c, p)), f.read(c)); });
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = fbmBounds(in(c, p), f.read(c)); };
        lib.push_back(std::move(d));
    }
    {
        NodeDef d = fractalNode(noiseNode("turbulence", "Turbulence",
                                          "Sum of absolute noise octaves: Σ amplitude·gainⁱ · |noise(frequency·lacunarityⁱ · p)|",
                                          fractalParamDefs(1.0, 1.0, 4)));
        const InputHandle p = inputHandle(d, "p");
        const FractalHandles f(d.params);
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            o[0] = Value::scalar(turbulence(vec3Of(in(c, p)), f.read(c)));
        };
        d.tangent = gradientTangent(p, [=](const NodeEvalContext& c) { return turbulenceGradient(vec3Of(in(c, p)), f.read(c)); });
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = turbulenceBounds(in(c, p), f.read(c)); };
        lib.push_back(std::move(d));
    }
    {
        std::vector<ParamDef> params = fractalParamDefs(2.0, 0.5, 8);
        params.push_back(floatParam("offset", 1.0, 0.0, 4.0, "Ridge offset: n = (offset − |noise|)²"));
        NodeDef d = fractalNode(noiseNode(
            "ridged_multifractal", "Ridged multifractal",
            "Musgrave's ridged multifractal as in the thesis's ridgedmf: sharp ridges, each octave weighted by the previous",
            std::move(params)));
        const InputHandle p = inputHandle(d, "p");
        const FractalHandles f(d.params);
        const ParamHandle offset = paramHandle(d, "offset");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            o[0] = Value::scalar(ridgedMultifractal(vec3Of(in(c, p)), f.read(c), num(c, offset)));
        };
        d.tangent = gradientTangent(p, [=](const NodeEvalContext& c) {
            return ridgedMultifractalGradient(vec3Of(in(c, p)), f.read(c), num(c, offset));
        });
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = ridgedMultifractalBounds(in(c, p), f.read(c), num(c, offset));
        };
        lib.push_back(std::move(d));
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
        const InputHandle x = inputHandle(d, "x");
        const ParamHandle frequency = paramHandle(d, "frequency");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            o[0] = Value::scalar(stripes(in(c, x)[0], num(c, frequency)));
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            const double slope = stripesDerivative(in(c.values, x)[0], num(c.values, frequency));
            for (std::size_t k = 0; k < c.count(); ++k) o[k] = Value::scalar(slope * inputTangent(c, x, k)[0]);
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = stripesBounds(in(c, x), num(c, frequency)); };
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
        const InputHandle a = inputHandle(d, "a"), b = inputHandle(d, "b"), t = inputHandle(d, "t");
        d.evaluate = componentwise([=](const NodeEvalContext& c, int i) {
            return in(c, a)[i] * (1.0 - in(c, t)[i]) + in(c, b)[i] * in(c, t)[i];
        });
        d.tangent = componentwiseTangent([=](const NodeTangentContext& c, int i, std::size_t k) {
            const double av = in(c.values, a)[i], bv = in(c.values, b)[i], tv = in(c.values, t)[i];
            return inputTangent(c, a, k)[i] * (1.0 - tv) + inputTangent(c, b, k)[i] * tv + (bv - av) * inputTangent(c, t, k)[i];
        });
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = mixBounds(in(c, a), in(c, b), in(c, t)); };
        lib.push_back(std::move(d));
    }
    {
        std::vector<ParamDef> params = {floatParam("min", 0.0, -1e6, 1e6, "Lower bound"),
                                        floatParam("max", 1.0, -1e6, 1e6, "Upper bound")};
        const ParamHandle min = paramHandle(params, "min"), max = paramHandle(params, "max");
        lib.push_back(unaryMath("clamp", "Clamp", "min(max(x, min), max)", std::move(params),
                                [=](double x, Params p) { return std::min(std::max(x, num(p, min)), num(p, max)); },
                                // min(max(x, lo), hi) by the min and max rules: x' where x ≥ lo and max(x, lo) ≤ hi.
                                [=](double x, double dx, Params p) {
                                    return x >= num(p, min) && std::max(x, num(p, min)) <= num(p, max) ? dx : 0.0;
                                },
                                [=](const ValueBounds& x, Params p) { return clampBounds(x, num(p, min), num(p, max)); }));
    }
    // A reroute bends a link (#17 item 4): its value is its input's, of any type. The interpreter
    // lowers it to nothing (core/graph_program.cpp); the generated code passes the value on.
    lib.push_back(unaryMath("reroute", "Reroute", "Passes its input on unchanged: a point to bend a link through", {},
                            [](double x, Params) { return x; }, [](double, double dx, Params) { return dx; },
                            [](const ValueBounds& x, Params) { return x; }));
    lib.push_back(unaryMath("abs", "Absolute", "|x|", {}, [](double x, Params) { return std::abs(x); },
                            [](double x, double dx, Params) { return signOf(x) * dx; },
                            [](const ValueBounds& x, Params) { return absBounds(x); }));
    {
        std::vector<ParamDef> params = {floatParam("exponent", 2.0, 0.01, 64.0, "The power")};
        const ParamHandle exponent = paramHandle(params, "exponent");
        lib.push_back(unaryMath("pow", "Power", "max(x, 0) ^ exponent (negative bases are clamped to 0, as GLSL leaves them undefined)",
                                std::move(params), [=](double x, Params p) { return std::pow(std::max(x, 0.0), num(p, exponent)); },
                                [=](double x, double dx, Params p) {
                                    return x > 0.0 ? num(p, exponent) * std::pow(x, num(p, exponent) - 1.0) * dx : 0.0;
                                },
                                [=](const ValueBounds& x, Params p) { return powBounds(x, num(p, exponent)); }));
    }
    lib.push_back(unaryMath("sin", "Sine", "sin(x), x in radians", {}, [](double x, Params) { return std::sin(x); },
                            [](double x, double dx, Params) { return std::cos(x) * dx; },
                            [](const ValueBounds& x, Params) { return sinBounds(x); }));
    {
        std::vector<ParamDef> params = {floatParam("inMin", 0.0, -1e6, 1e6, "Input value mapped to outMin"),
                                        floatParam("inMax", 1.0, -1e6, 1e6, "Input value mapped to outMax"),
                                        floatParam("outMin", 0.0, -1e6, 1e6, "Output for inMin"),
                                        floatParam("outMax", 1.0, -1e6, 1e6, "Output for inMax")};
        const ParamHandle inMin = paramHandle(params, "inMin"), inMax = paramHandle(params, "inMax"),
                          outMin = paramHandle(params, "outMin"), outMax = paramHandle(params, "outMax");
        lib.push_back(unaryMath("remap", "Remap", "Maps [inMin, inMax] linearly onto [outMin, outMax] (no clamping)", std::move(params),
                                [=](double x, Params p) {
                                    return num(p, outMin) +
                                           (x - num(p, inMin)) * (num(p, outMax) - num(p, outMin)) / (num(p, inMax) - num(p, inMin));
                                },
                                [=](double, double dx, Params p) {
                                    return dx * (num(p, outMax) - num(p, outMin)) / (num(p, inMax) - num(p, inMin));
                                },
                                [=](const ValueBounds& x, Params p) {
                                    return remapBounds(x, num(p, inMin), num(p, inMax), num(p, outMin), num(p, outMax));
                                }));
        lib.back().checkParams = [=](Params p, std::vector<std::string>& problems) {
            if (num(p, inMin) == num(p, inMax))
                problems.push_back("remap needs inMin ≠ inMax (both are " + formatNumber(num(p, inMin)) + ")");
        };
        // Spans and scales float32 cannot hold (warnings: the CPU's double can).
        lib.back().paramWarnings = [=](Params p, std::vector<ParamWarning>& warnings) {
            remapFloat32Warnings(num(p, inMin), num(p, inMax), num(p, outMin), num(p, outMax), warnings);
        };
    }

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
        const InputHandle v = inputHandle(d, "v");
        // Output i (x, y, z) is component i.
        d.evaluate = [v](const NodeEvalContext& c, std::span<Value> o) {
            for (int i = 0; i < 3; ++i) o[static_cast<std::size_t>(i)] = Value::scalar(in(c, v)[i]);
        };
        d.tangent = [v](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t i = 0; i < 3; ++i)
                for (std::size_t k = 0; k < c.count(); ++k) o[i * c.count() + k] = Value::scalar(inputTangent(c, v, k)[int(i)]);
        };
        d.bounds = [v](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            for (int i = 0; i < 3; ++i) o[static_cast<std::size_t>(i)] = splitComponentBounds(in(c, v), i);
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
        const InputHandle x = inputHandle(d, "x"), y = inputHandle(d, "y"), z = inputHandle(d, "z");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) { o[0] = Value::vec3(in(c, x)[0], in(c, y)[0], in(c, z)[0]); };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            for (std::size_t k = 0; k < c.count(); ++k)
                o[k] = Value::vec3(inputTangent(c, x, k)[0], inputTangent(c, y, k)[0], inputTangent(c, z, k)[0]);
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) { o[0] = combineBounds(in(c, x), in(c, y), in(c, z)); };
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
        const InputHandle point = inputHandle(d, "p");
        const ParamHandle scale = paramHandle(d, "scale"), translate = paramHandle(d, "translate");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            const Value& p = in(c, point);
            const Vec3d s = vec3Of(c, scale), t = vec3Of(c, translate);
            o[0] = Value::vec3(p[0] * s[0] + t[0], p[1] * s[1] + t[1], p[2] * s[2] + t[2]);
        };
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            const Vec3d s = vec3Of(c.values, scale);
            for (std::size_t k = 0; k < c.count(); ++k) {
                const Value& dp = inputTangent(c, point, k);
                o[k] = Value::vec3(dp[0] * s[0], dp[1] * s[1], dp[2] * s[2]);
            }
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = transformBounds(in(c, point), vec3Of(c, scale), vec3Of(c, translate));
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
        const InputHandle uvIn = inputHandle(d, "uv");
        const ParamHandle tilingParam = paramHandle(d, "tiling"), channel = paramHandle(d, "channel");
        d.evaluate = [=](const NodeEvalContext& c, std::span<Value> o) {
            const Value& uv = in(c, uvIn);
            const auto& tiling = paramValue(c, tilingParam).number;
            o[0] = Value::scalar(c.image ? c.image->sample(uv[0] * tiling[0], uv[1] * tiling[1], intOf(c, channel)) : 0.0);
        };
        // The derivative of the bilinear filter sample() uses (core/image.h: which side at texel centres).
        d.tangent = [=](const NodeTangentContext& c, std::span<Value> o) {
            if (!c.values.image) return;
            const Value& uv = in(c.values, uvIn);
            const auto& tiling = paramValue(c.values, tilingParam).number;
            const auto g = c.values.image->sampleGradient(uv[0] * tiling[0], uv[1] * tiling[1], intOf(c.values, channel));
            for (std::size_t k = 0; k < c.count(); ++k) {
                const Value& duv = inputTangent(c, uvIn, k);
                o[k] = Value::scalar(g[0] * tiling[0] * duv[0] + g[1] * tiling[1] * duv[1]);
            }
        };
        d.bounds = [=](const NodeBoundsContext& c, std::span<ValueBounds> o) {
            o[0] = imageHeightBounds(in(c, uvIn), paramValue(c, tilingParam).number, intOf(c, channel), c.image);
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
