// Building blocks of the node library's table (core/node_library.cpp and core/nodes/*.cpp): pin and
// parameter constructors, accessors of a node's inputs and parameters, and the shapes most node types
// share (componentwise math, noise over a point, fractal sums).
#pragma once
#include <algorithm>
#include <cmath>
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
// For NodeEvalContext and NodeBoundsContext alike.
template <typename Context>
double num(const Context& c, int param) { return c.params[static_cast<std::size_t>(param)].number[0]; }
inline const Value& in(const NodeEvalContext& c, int input) { return c.inputs[static_cast<std::size_t>(input)]; }
inline const ValueBounds& in(const NodeBoundsContext& c, int input) { return c.inputs[static_cast<std::size_t>(input)]; }

template <typename Context>
FractalParams fractalParams(const Context& c) {
    // Shared parameter order of the fractal nodes: frequency, amplitude, octaves, lacunarity, gain.
    return {num(c, 0), num(c, 1), c.params[2].asInt(), num(c, 3), num(c, 4)};
}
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

// The rule of a node whose output is a function of its first input p alone: out' = ∇f(p) · p'.
template <typename Gradient>
NodeTangentFunction gradientTangent(Gradient gradient) {
    return [gradient](const NodeTangentContext& c, std::span<Value> out) {
        const Vec3d g = gradient(c.values);
        for (std::size_t k = 0; k < c.count(); ++k) {
            const Value& dp = c.inputTangent(0, k);
            out[k] = Value::scalar(g[0] * dp[0] + g[1] * dp[1] + g[2] * dp[2]);
        }
    };
}

// Derivative rules of the math nodes, from values and derivatives of their inputs.
using BinaryDerivative = double (*)(double a, double b, double da, double db);
using UnaryDerivative = double (*)(double x, double dx, const NodeEvalContext& c);

// Bounds rules take their inputs and parameters as values (core/bounds_rules.h).
using BinaryBounds = ValueBounds (*)(const ValueBounds& a, const ValueBounds& b);
using UnaryBounds = ValueBounds (*)(const ValueBounds& x, const NodeBoundsContext& c);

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
    d.evaluate = componentwise([op](const NodeEvalContext& c, int i) { return op(in(c, 0)[i], in(c, 1)[i]); });
    d.tangent = componentwiseTangent([derivative](const NodeTangentContext& c, int i, std::size_t k) {
        return derivative(in(c.values, 0)[i], in(c.values, 1)[i], c.inputTangent(0, k)[i], c.inputTangent(1, k)[i]);
    });
    d.bounds = [bounds](const NodeBoundsContext& c, std::span<ValueBounds> out) { out[0] = bounds(in(c, 0), in(c, 1)); };
    return d;
}

inline NodeDef unaryMath(std::string type, std::string title, std::string description, std::vector<ParamDef> params,
                  double (*op)(double, const NodeEvalContext&), UnaryDerivative derivative, UnaryBounds bounds) {
    NodeDef d;
    d.type = std::move(type);
    d.title = std::move(title);
    d.category = NodeCategory::Math;
    d.description = std::move(description);
    d.inputs = {genericIn("x", "Input")};
    d.outputs = {genericOut()};
    d.params = std::move(params);
    d.evaluate = componentwise([op](const NodeEvalContext& c, int i) { return op(in(c, 0)[i], c); });
    d.tangent = componentwiseTangent([derivative](const NodeTangentContext& c, int i, std::size_t k) {
        return derivative(in(c.values, 0)[i], c.inputTangent(0, k)[i], c.values);
    });
    d.bounds = [bounds](const NodeBoundsContext& c, std::span<ValueBounds> out) { out[0] = bounds(in(c, 0), c); };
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

inline NodeDef noiseNode(std::string type, std::string title, std::string description, std::vector<ParamDef> params,
                  NodeEvalFunction eval, NodeTangentFunction tangent, NodeBoundsFunction bounds) {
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
    d.evaluate = std::move(eval);
    d.tangent = std::move(tangent);
    d.bounds = std::move(bounds);
    return d;
}

// A fractal node (fbm, turbulence, ridged multifractal): see NodeDef::octaveLoop.
inline NodeDef fractalNode(NodeDef d) {
    d.octaveLoop = true;
    return d;
}

}  // namespace relevo::node_builders
