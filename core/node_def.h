// Node definitions as data: pins, parameters and behaviour of every node type, in one table that the
// preset loader, validator, CPU evaluator, GLSL generator and the editor's inspector all read.
#pragma once
#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/types.h"

namespace relevo {

// What an unlinked input reads. Required inputs must be linked (validation reports it otherwise).
enum class InputDefault { Required, Constant, Position, Uv, Normal };

struct PinDef {
    std::string name;
    PinType type = PinType::Float;
    std::string description;
    InputDefault fallback = InputDefault::Required;
    std::array<double, 3> constant{0.0, 0.0, 0.0};  // for InputDefault::Constant: the default value
    // InputDefault::Constant: the index of the node's parameter that holds what the unlinked input
    // reads (its inline value, named as the pin); set by nodeLibrary(), -1 otherwise.
    int valueParam = -1;
    bool color = false;  // a Vec3 that is a linear RGB colour: an input's inline value is a Color parameter, an output's preview shows the colour
};

struct ParamDef {
    std::string name;
    ParamType type = ParamType::Float;
    ParamValue defaultValue;
    double min = 0.0;  // inclusive range, per component; for String: max length in bytes
    double max = 0.0;
    std::string description;
    std::vector<std::string> enumNames;  // Enum only
    // The inline value of the input pin of the same name (PinDef::valueParam): read where that input
    // is unlinked, never passed to the node's functions (they take the input instead).
    bool inputValue = false;
    // Of a list (a ramp's stops, a curve's points): the entry this parameter belongs to, in use while
    // below the node's count (NodeDef::listCount); -1 otherwise.
    int listSlot = -1;
};

// The surface point a graph is evaluated at: the undisplaced object-space position, its uv, normal.
struct SurfacePoint {
    std::array<double, 3> position{0, 0, 0};
    std::array<double, 2> uv{0, 0};
    std::array<double, 3> normal{0, 0, 1};
};

// How the surface point moves along one tangent direction: d(position), d(uv), d(normal). The seeds of
// forward-mode derivatives (Evaluator::evaluateJet).
struct SurfaceTangent {
    std::array<double, 3> position{0, 0, 0};
    std::array<double, 2> uv{0, 0};
    std::array<double, 3> normal{0, 0, 0};
};

class ImageSampler;

// Everything a node's CPU implementation sees.
struct NodeEvalContext {
    const SurfacePoint& point;
    std::span<const Value> inputs;        // converted to the pins' concrete types
    std::span<const ParamValue> params;   // in the definition's order
    PinType genericType;                  // the node's resolved generic type (Float when unused)
    const ImageSampler* image;            // set for nodes that read an image, else null
};
using NodeEvalFunction = std::function<void(const NodeEvalContext&, std::span<Value> outputs)>;

// Everything a node's bounds rule sees: bounds of its inputs over a domain (core/bounds.h). The rule
// must bound every value its evaluate() can give for inputs within those bounds (docs/MATH.md
// "Interval analysis of a graph").
struct NodeBoundsContext {
    const BoundsDomain& domain;           // where the surface point can be
    std::span<const ValueBounds> inputs;  // converted to the pins' concrete types
    std::span<const ParamValue> params;   // in the definition's order
    PinType genericType;                  // the node's resolved generic type (Float when unused)
    const ImageBounds* image;             // for nodes that read an image; null when it could not be read
};
using NodeBoundsFunction = std::function<void(const NodeBoundsContext&, std::span<ValueBounds> outputs)>;

// Everything a node's derivative rule sees: its values (as evaluate() saw and gave them) and the
// derivatives of its inputs along each of the tangents (forward mode, all tangents at once so that a
// noise gradient is formed once per point). Derivatives have the types of the values they belong to.
struct NodeTangentContext {
    const NodeEvalContext& values;
    std::span<const Value> outputs;            // what evaluate() gave
    std::span<const SurfaceTangent> tangents;  // how the surface point moves, one entry per tangent
    std::span<const Value> inputTangents;      // input i along tangent k at [i · tangents.size() + k]

    std::size_t count() const { return tangents.size(); }
    const Value& inputTangent(int input, std::size_t k) const {
        return inputTangents[static_cast<std::size_t>(input) * tangents.size() + k];
    }
};
// Writes output o's derivative along tangent k to outputTangents[o · count() + k] (each preset to a
// zero Value of the output's type). Every node type brings one (docs/MATH.md, "Derivatives of the node
// library and the exact displaced normal", lists the choices made where a node is not differentiable).
using NodeTangentFunction = std::function<void(const NodeTangentContext&, std::span<Value> outputTangents)>;

// Rules between a node's parameters that their ranges cannot state (remap's inMin ≠ inMax): each
// broken rule appended as a sentence, which validate() reports at the node's /params. Parameters in
// the definition's order, missing ones at their defaults.
using NodeParamCheck = std::function<void(std::span<const ParamValue> params, std::vector<std::string>& problems)>;

// Rules between a node's parameters whose breach is a warning, not an error: values the CPU's double
// follows but the GPU's float32 cannot (remap's inMin and inMax one float32 apart). Each broken rule
// appended as the parameter it is about and a sentence; appendNumericGuardWarnings
// (core/numeric_guards.h) reports them at the node's /params/<param>. Parameters as for checkParams.
struct ParamWarning {
    std::string param;
    std::string message;
};
using NodeParamWarnings = std::function<void(std::span<const ParamValue> params, std::vector<ParamWarning>& warnings)>;

// In the order the editor's add menu lists them; Blender's names where it has them.
enum class NodeCategory { Input, Noise, Texture, Math, Vector, Color, Image, Output };

// A widget the inspector draws for the node besides its parameters' rows (app/editor/ramp_widgets.h).
enum class NodeEditorWidget { None, ColorRamp, FloatCurve };
std::string_view categoryName(NodeCategory c);

struct NodeDef {
    std::string type;         // the preset's "type", e.g. "ridged_multifractal"
    std::string title;        // shown in the editor, e.g. "Ridged multifractal"
    NodeCategory category = NodeCategory::Math;
    std::string description;  // one line
    std::vector<PinDef> inputs;
    std::vector<PinDef> outputs;
    std::vector<ParamDef> params;
    NodeEvalFunction evaluate;
    NodeBoundsFunction bounds;  // guaranteed bounds of the outputs (every node type has one)
    NodeTangentFunction tangent;  // derivatives of the outputs from those of the inputs (every node type has one)
    NodeParamCheck checkParams;   // optional
    NodeParamWarnings paramWarnings;  // optional
    NodeEditorWidget editor = NodeEditorWidget::None;
    int listCount = -1;  // the Int parameter that counts the list entries in use (ParamDef::listSlot)
    bool readsImage = false;         // its "path" parameter names an image file
    bool readsSurfacePoint = false;  // its GLSL function takes (posObject, uv, normalObject) first
    // A fractal sum over an "octaves" parameter: its GLSL snippet is an octave protocol (_begin,
    // _octave, _end) that the generator runs in a loop shared with the other fractal nodes ready at
    // the same time, instead of one node function with a loop of its own (core/glsl_generator.cpp).
    bool octaveLoop = false;
    // Perlin noise evaluations per sample (per octave when octaveLoop): what core/graph_cost.h counts.
    int noiseEvaluations = 0;
    // Indices of Int/Enum parameters the generated programs take as integer constants instead of
    // uniforms, so the GLSL compiler folds away the branches they pick (a Voronoi's feature and metric,
    // a fractal's basis): a program then holds only the code its choice runs. Changing one changes the
    // generated code (a new program); the graph interpreter reads them from its buffers like any other.
    std::vector<int> specialisedParams;
    // Optional: the same count from the node's parameters (in the definition's order), where they set
    // it (a fractal's basis, a warp's octaves); per octave when octaveLoop. Overrides noiseEvaluations.
    std::function<int(std::span<const ParamValue> params)> noiseCost;

    int inputIndex(std::string_view name) const;   // -1 when absent
    int outputIndex(std::string_view name) const;
    int paramIndex(std::string_view name) const;
};

// The value an unlinked input reads when its fallback is InputDefault::Constant: its inline value from
// `params` (the node's parameters in definition order), else the pin's own constant.
inline const std::array<double, 3>& constantInputValue(const PinDef& pin, std::span<const ParamValue> params) {
    return pin.valueParam >= 0 ? params[static_cast<std::size_t>(pin.valueParam)].number : pin.constant;
}

// The node library, sorted by type name.
const std::vector<NodeDef>& nodeLibrary();
const NodeDef* findNodeDef(std::string_view type);

// The material output node's type; a valid graph has exactly one.
inline constexpr std::string_view kOutputNodeType = "output";

}  // namespace relevo
