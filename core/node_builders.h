// Building blocks of the node library's table (core/node_library.cpp and core/nodes/*.cpp): pin and
// parameter constructors, accessors of a node's inputs and parameters, and the shapes most node types
// share (componentwise math, noise over a point, fractal sums).
#pragma once
#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "core/bounds_rules.h"
#include "core/node_def.h"
#include "core/noise_functions.h"

namespace relevo::node_builders {

inline PinDef required(std::string name, PinType type, std::string description) {
    return {std::move(name), type, std::move(description), InputDefault::Required, {0, 0, 0}};
}
inline PinDef fallback(std::string name, PinType type, InputDefault source, std::string description) {
    return {std::move(name), type, std::move(description), source, {0, 0, 0}};
}
inline PinDef constantFallback(std::string name, PinType type, std::array<double, 3> value, std::string description) {
    return {std::move(name), type, std::move(description), InputDefault::Constant, value};
}
// A linear RGB colour input whose inline value starts at `value` (edited with a colour picker).
inline PinDef colorInput(std::string name, std::array<double, 3> value, std::string description) {
    PinDef p = constantFallback(std::move(name), PinType::Vec3, value, std::move(description));
    p.color = true;
    return p;
}
inline PinDef output(std::string name, PinType type, std::string description) {
    return {std::move(name), type, std::move(description), InputDefault::Required, {0, 0, 0}};
}
// A Vec3 output that is a linear RGB colour (node previews show it as the colour it is).
inline PinDef colorOutput(std::string name, std::string description) {
    PinDef p = output(std::move(name), PinType::Vec3, std::move(description));
    p.color = true;
    return p;
}
inline ParamDef floatParam(std::string name, double value, double min, double max, std::string description) {
    return {std::move(name), ParamType::Float, ParamValue::makeFloat(value), min, max, std::move(description), {}};
}
inline ParamDef intParam(std::string name, int value, int min, int max, std::string description) {
    return {std::move(name), ParamType::Int, ParamValue::makeInt(value), double(min), double(max),
            std::move(description), {}};
}
inline ParamDef vec2Param(std::string name, double x, double y, double min, double max, std::string description) {
    return {std::move(name), ParamType::Vec2, ParamValue::makeVec2(x, y), min, max, std::move(description), {}};
}
inline ParamDef vec3Param(std::string name, std::array<double, 3> v, double min, double max, std::string description) {
    return {std::move(name), ParamType::Vec3, ParamValue::makeVec3(v[0], v[1], v[2]), min, max,
            std::move(description), {}};
}
inline ParamDef colorParam(std::string name, std::array<double, 3> v, std::string description) {
    return {std::move(name), ParamType::Color, ParamValue::makeColor(v[0], v[1], v[2]), 0.0, 1.0,
            std::move(description), {}};
}
inline ParamDef stringParam(std::string name, std::string value, int maxLength, std::string description) {
    return {std::move(name), ParamType::String, ParamValue::makeString(std::move(value)), 0.0, double(maxLength),
            std::move(description), {}};
}
inline ParamDef enumParam(std::string name, int value, std::vector<std::string> names, std::string description) {
    const double last = double(names.size()) - 1;
    return {std::move(name), ParamType::Enum, ParamValue::makeEnum(value), 0.0, last, std::move(description),
            std::move(names)};
}

inline Vec3d vec3Of(const Value& v) { return {v[0], v[1], v[2]}; }
inline Vec3d vec3Of(const ParamValue& v) { return {v.number[0], v.number[1], v.number[2]}; }

// [SECTION] Parameters and inputs by name
// A node type's functions (evaluate, tangent, bounds, checkParams, noiseCost) read its parameters and
// inputs through handles found by name once, when the definition is built, and captured by value in
// those functions. The definition's own lists are then the only place the order of its parameters and
// pins is written: a parameter moved, added or renamed there is found again by the same name (or
// building the library fails at once, naming it) instead of silently reading a neighbour's value, and
// no evaluation pays a string lookup. Nothing here takes a literal position: the accessors take only
// handles, so `num(c, 0)` does not compile. (The GLSL side is coupled to the lists by name too:
// tests/core/glsl_signature_test.cpp checks every snippet's arguments against them.)
inline constexpr std::size_t kNoHandle = static_cast<std::size_t>(-1);
struct ParamHandle {
    std::size_t index = kNoHandle;  // default: none yet (an array of handles filled in a loop)
    ParamHandle() = default;
    explicit ParamHandle(std::size_t i) : index(i) {}
};
struct InputHandle {
    std::size_t index = kNoHandle;
    InputHandle() = default;
    explicit InputHandle(std::size_t i) : index(i) {}
};

[[noreturn]] inline void missingName(std::string_view kind, std::string_view name) {
    throw std::logic_error("node library: no " + std::string(kind) + " named '" + std::string(name) + "'");
}
// The parameter of that name in a list of parameters (a definition's, before or after it is assembled).
inline ParamHandle paramHandle(std::span<const ParamDef> params, std::string_view name) {
    for (std::size_t i = 0; i < params.size(); ++i)
        if (params[i].name == name) return ParamHandle(i);
    missingName("parameter", name);
}
inline ParamHandle paramHandle(const NodeDef& d, std::string_view name) { return paramHandle(d.params, name); }
inline InputHandle inputHandle(const NodeDef& d, std::string_view name) {
    for (std::size_t i = 0; i < d.inputs.size(); ++i)
        if (d.inputs[i].name == name) return InputHandle(i);
    missingName("input", name);
}
// Positions as NodeDef keeps them (specialisedParams, listCount).
inline int indexOf(ParamHandle h) { return static_cast<int>(h.index); }

// A node's parameters in the definition's order (checkParams and noiseCost get them so; contexts hold them).
using Params = std::span<const ParamValue>;
inline const ParamValue& paramValue(Params p, ParamHandle h) { return p[h.index]; }
inline double num(Params p, ParamHandle h) { return p[h.index].number[0]; }
inline int intOf(Params p, ParamHandle h) { return p[h.index].asInt(); }
inline Vec3d vec3Of(Params p, ParamHandle h) { return vec3Of(p[h.index]); }
// The same from a NodeEvalContext or NodeBoundsContext (a tangent rule passes c.values).
template <typename Context>
concept HasParams = requires(const Context& c) { Params(c.params); };
template <HasParams Context>
const ParamValue& paramValue(const Context& c, ParamHandle h) { return paramValue(Params(c.params), h); }
template <HasParams Context>
double num(const Context& c, ParamHandle h) { return num(Params(c.params), h); }
template <HasParams Context>
int intOf(const Context& c, ParamHandle h) { return intOf(Params(c.params), h); }
template <HasParams Context>
Vec3d vec3Of(const Context& c, ParamHandle h) { return vec3Of(Params(c.params), h); }

inline const Value& in(const NodeEvalContext& c, InputHandle h) { return c.inputs[h.index]; }
inline const ValueBounds& in(const NodeBoundsContext& c, InputHandle h) { return c.inputs[h.index]; }
// The derivative of an input along tangent k.
inline const Value& inputTangent(const NodeTangentContext& c, InputHandle h, std::size_t k) {
    return c.inputTangent(static_cast<int>(h.index), k);
}

// The parameters every fractal node shares (fractalParamDefs), found by name.
struct FractalHandles {
    ParamHandle frequency, amplitude, octaves, lacunarity, gain;
    explicit FractalHandles(std::span<const ParamDef> params)
        : frequency(paramHandle(params, "frequency")), amplitude(paramHandle(params, "amplitude")),
          octaves(paramHandle(params, "octaves")), lacunarity(paramHandle(params, "lacunarity")),
          gain(paramHandle(params, "gain")) {}
    FractalParams read(Params p) const {
        return {num(p, frequency), num(p, amplitude), intOf(p, octaves), num(p, lacunarity), num(p, gain)};
    }
    template <HasParams Context>
    FractalParams read(const Context& c) const { return read(Params(c.params)); }
};
inline std::vector<ParamDef> fractalParamDefs(double frequency, double amplitude, int octaves) {
    return {floatParam("frequency", frequency, 0.0, 1000.0, "Frequency of the first octave"),
            floatParam("amplitude", amplitude, -100.0, 100.0, "Amplitude of the first octave"),
            intParam("octaves", octaves, 1, 16, "Number of noise octaves summed"),
            floatParam("lacunarity", 2.0, 1.0, 8.0, "Frequency multiplier from one octave to the next"),
            floatParam("gain", 0.5, 0.0, 1.0, "Amplitude multiplier from one octave to the next")};
}

// A componentwise node over the generic type: out[i] = f(inputs[..][i], params).
template <typename F>
NodeEvalFunction componentwise(F f) {
    return [f](const NodeEvalContext& c, std::span<Value> out) {
        out[0].type = c.genericType;
        for (int i = 0; i < dimension(c.genericType); ++i) out[0][i] = f(c, i);
    };
}

// Its derivative rule: out'[k][i] = f(c, i, k), the derivative of component i along tangent k.
template <typename F>
NodeTangentFunction componentwiseTangent(F f) {
    return [f](const NodeTangentContext& c, std::span<Value> out) {
        for (std::size_t k = 0; k < c.count(); ++k) {
            out[k].type = c.values.genericType;
            for (int i = 0; i < dimension(c.values.genericType); ++i) out[k][i] = f(c, i, k);
        }
    };
}

// The rule of a node whose outputs do not move with the surface point: every derivative is 0 (the
// evaluator presets them).
inline void constantTangent(const NodeTangentContext&, std::span<Value>) {}

// The rule of a node whose output is a function of its input p alone: out' = ∇f(p) · p'.
template <typename Gradient>
NodeTangentFunction gradientTangent(InputHandle p, Gradient gradient) {
    return [p, gradient](const NodeTangentContext& c, std::span<Value> out) {
        const Vec3d g = gradient(c.values);
        for (std::size_t k = 0; k < c.count(); ++k) {
            const Value& dp = inputTangent(c, p, k);
            out[k] = Value::scalar(g[0] * dp[0] + g[1] * dp[1] + g[2] * dp[2]);
        }
    };
}

// Derivative rules of the binary math nodes, from values and derivatives of their inputs.
using BinaryDerivative = double (*)(double a, double b, double da, double db);
// Bounds rules take their inputs and parameters as values (core/bounds_rules.h).
using BinaryBounds = ValueBounds (*)(const ValueBounds& a, const ValueBounds& b);

// A generic input whose inline value (unlinked) starts at `value` in every component.
inline PinDef genericIn(std::string name, std::string description, double value = 0.0) {
    return constantFallback(std::move(name), PinType::Generic, {value, value, value}, std::move(description));
}
inline PinDef genericOut() { return output("out", PinType::Generic, "Result, of the inputs' type"); }

// `identity`: the inline values a and b start at (1 for multiply and divide, so that linking one
// input leaves the other a factor of 1).
inline NodeDef binaryMath(std::string type, std::string title, std::string description, double (*op)(double, double),
                   BinaryDerivative derivative, BinaryBounds bounds, double identity = 0.0) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Math;
    d.description = std::move(description);
    d.inputs = {genericIn("a", "First operand", identity), genericIn("b", "Second operand", identity)};
    d.outputs = {genericOut()};
    const InputHandle a = inputHandle(d, "a"), b = inputHandle(d, "b");
    d.evaluate = componentwise([op, a, b](const NodeEvalContext& c, int i) { return op(in(c, a)[i], in(c, b)[i]); });
    d.tangent = componentwiseTangent([derivative, a, b](const NodeTangentContext& c, int i, std::size_t k) {
        return derivative(in(c.values, a)[i], in(c.values, b)[i], inputTangent(c, a, k)[i], inputTangent(c, b, k)[i]);
    });
    d.bounds = [bounds, a, b](const NodeBoundsContext& c, std::span<ValueBounds> out) { out[0] = bounds(in(c, a), in(c, b)); };
    return d;
}

// A componentwise function of one generic input x and the parameters: op(x, params) its value,
// derivative(x, dx, params) its derivative, bounds(x bounds, params) its bounds rule. The callables
// read the parameters through handles they captured (paramHandle on `params`).
template <typename Op, typename Derivative, typename Bounds>
NodeDef unaryMath(std::string type, std::string title, std::string description, std::vector<ParamDef> params, Op op,
                  Derivative derivative, Bounds bounds) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Math;
    d.description = std::move(description);
    d.inputs = {genericIn("x", "Input")};
    d.outputs = {genericOut()};
    d.params = std::move(params);
    const InputHandle x = inputHandle(d, "x");
    d.evaluate = componentwise([op, x](const NodeEvalContext& c, int i) { return op(in(c, x)[i], c.params); });
    d.tangent = componentwiseTangent([derivative, x](const NodeTangentContext& c, int i, std::size_t k) {
        return derivative(in(c.values, x)[i], inputTangent(c, x, k)[i], c.values.params);
    });
    d.bounds = [bounds, x](const NodeBoundsContext& c, std::span<ValueBounds> out) { out[0] = bounds(in(c, x), c.params); };
    return d;
}

inline NodeDef sourceNode(std::string type, std::string title, std::string description, PinDef out,
                   std::vector<ParamDef> params, NodeEvalFunction eval, NodeTangentFunction tangent,
                   NodeBoundsFunction bounds) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Input;
    d.description = std::move(description);
    d.outputs = {std::move(out)};
    d.params = std::move(params);
    d.evaluate = std::move(eval);
    d.tangent = std::move(tangent);
    d.bounds = std::move(bounds);
    return d;
}

inline NodeDef surfacePointNode(std::string type, std::string title, std::string description, PinDef out, NodeEvalFunction eval,
                         NodeTangentFunction tangent, NodeBoundsFunction bounds) {
    NodeDef d = sourceNode(std::move(type), std::move(title), std::move(description), std::move(out), {}, std::move(eval),
                           std::move(tangent), std::move(bounds));
    d.readsSurfacePoint = true;
    return d;
}

// A noise node of one input p (a point): the caller sets its evaluate, tangent and bounds, with handles
// from the definition this returns.
inline NodeDef noiseNode(std::string type, std::string title, std::string description, std::vector<ParamDef> params) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Noise;
    d.noiseEvaluations = 1;
    d.description = std::move(description);
    d.inputs = {fallback("p", PinType::Vec3, InputDefault::Position,
                         "Point to sample (unlinked: the undisplaced object-space position)")};
    d.outputs = {output("out", PinType::Float, "Noise value")};
    d.params = std::move(params);
    return d;
}

// A fractal node (fbm, turbulence, ridged multifractal): see NodeDef::octaveLoop.
inline NodeDef fractalNode(NodeDef d) {
    d.octaveLoop = true;
    return d;
}

}  // namespace relevo::node_builders
