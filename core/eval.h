// The CPU reference evaluator: runs a validated graph in double precision. It is the truth that GPU
// results, gradients and baked images are tested against.
#pragma once
#include <memory>
#include <optional>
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
    void run(const SurfacePoint& point, std::vector<Value>& slots, std::size_t stepCount) const;
    Value fallbackValue(const PinDef& pin, PinType type, const SurfacePoint& point) const;

    ValidatedGraph validated_;
    std::vector<Step> steps_;
    int slotCount_ = 0;
    int outputStep_ = -1;
};

// Resolves a preset-relative path: absolute paths stay, relative ones join baseDir.
std::string resolvePath(const std::string& baseDir, const std::string& path);

}  // namespace relevo
