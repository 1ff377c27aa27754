// The CPU reference evaluator: runs a validated graph in double precision. It is the truth that GPU
// results, gradients and baked images are tested against.
#pragma once
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/graph.h"
#include "core/image.h"
#include "core/node_def.h"
#include "core/validate.h"

namespace relevo {

struct MaterialSample {
    double displacement = 0.0;
    std::array<double, 3> baseColor{0.8, 0.8, 0.8};
};

// The most tangents one jet evaluation takes (SurfaceTangent is in core/node_def.h).
inline constexpr int kMaxTangents = 8;

// The displacement and its derivative along each tangent (forward mode, exact up to rounding).
struct MaterialJet {
    double displacement = 0;
    std::vector<double> derivatives;  // one per tangent
};

// A value and its derivative along each tangent (of the value's type).
struct ValueJet {
    Value value;
    std::vector<Value> derivatives;  // one per tangent
};

// Seeds for partial derivatives: d/dx, d/dy, d/dz of the position (uv and normal held fixed), then,
// with withUv, d/du and d/dv of the uv (position and normal held fixed).
std::vector<SurfaceTangent> partialTangents(bool withUv);

class Evaluator {
public:
    // Builds an evaluator for a graph; fails (with diagnostics) if the graph does not validate or an
    // image cannot be loaded. Relative image paths are resolved against baseDir. images may be null
    // when the graph has no image node.
    static std::optional<Evaluator> create(const Graph& graph, Diagnostics& diagnostics, ImageLoader* images = nullptr,
                                           const std::string& baseDir = {});

    MaterialSample evaluate(const SurfacePoint& point) const;
    // Every output value of a node at the point (for per-node previews and GPU cross-checks).
    std::vector<Value> evaluateNode(const SurfacePoint& point, NodeId node) const;

    // The displacement and its derivatives along the tangents (at most kMaxTangents; more are
    // ignored): every node's NodeDef::tangent rule, chained in topological order. Where a node is not
    // differentiable the derivative is the one its rule chooses (docs/MATH.md, "Derivatives of the node
    // library and the exact displaced normal").
    MaterialJet evaluateJet(const SurfacePoint& point, std::span<const SurfaceTangent> tangents) const;
    // Every output of a node with its derivatives along the tangents; empty for an unknown node.
    std::vector<ValueJet> evaluateNodeJet(const SurfacePoint& point, std::span<const SurfaceTangent> tangents,
                                          NodeId node) const;

    const ValidatedGraph& validated() const { return validated_; }

private:
    struct Step {
        NodeId id;
        const NodeDef* def;
        std::vector<ParamValue> params;
        std::vector<int> inputSlots;  // slot of the linked output, or -1 for the pin's fallback
        std::vector<PinType> inputTypes;
        int firstOutputSlot;
        PinType genericType;
        std::shared_ptr<const ImageSampler> image;
    };
    // Values of the slots and their derivatives: slot s along tangent k at tangents[s · count + k].
    struct JetSlots {
        std::vector<Value> values;
        std::vector<Value> tangents;
    };
    void run(const SurfacePoint& point, std::vector<Value>& slots, std::size_t stepCount) const;
    void runJet(const SurfacePoint& point, std::span<const SurfaceTangent> tangents, JetSlots& slots,
                std::size_t stepCount) const;
    // Input i of a step and its derivatives, as the step's pin reads them.
    Value inputValue(const Step& step, std::size_t i, const std::vector<Value>& values, const SurfacePoint& point) const;
    void inputTangents(const Step& step, std::size_t i, const JetSlots& slots, std::span<const SurfaceTangent> tangents,
                       std::span<Value> out) const;
    static Value fallbackValue(const PinDef& pin, PinType type, const SurfacePoint& point, std::span<const ParamValue> params);
    static Value fallbackTangent(const PinDef& pin, PinType type, const SurfaceTangent& tangent);

    ValidatedGraph validated_;
    std::vector<Step> steps_;
    int slotCount_ = 0;
    int outputStep_ = -1;
};

// Resolves a preset-relative path: absolute paths stay, relative ones join baseDir.
std::string resolvePath(const std::string& baseDir, const std::string& path);

}  // namespace relevo
