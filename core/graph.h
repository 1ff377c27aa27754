// The material graph: nodes with stable integer ids, typed pins and links. A plain model with no
// knowledge of files, GL or UI; validation and evaluation live beside it.
#pragma once
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace relevo {

using NodeId = int;

struct PinRef {
    NodeId node = 0;
    std::string pin;
    bool operator==(const PinRef&) const = default;
    auto operator<=>(const PinRef&) const = default;
};

struct Link {
    PinRef from;  // an output pin
    PinRef to;    // an input pin
    bool operator==(const Link&) const = default;
};

struct Node {
    NodeId id = 0;
    std::string type;
    std::map<std::string, ParamValue> params;  // by parameter name; missing ones take the default
    // Muted (bypassed): not evaluated; each output passes on what the node's first input of the same
    // type receives, or nothing (its consumers read their own defaults). validate() does the bypass.
    bool muted = false;
    bool operator==(const Node&) const = default;
};

// Material-level settings: how the material is displaced and previewed.
enum class SurfaceKind { Sphere, Cylinder, Torus, Plane };
// Uniform: the thesis's fixed levels (tessInner/tessOuter) on every patch. Adaptive: levels from each
// edge's size on screen (pixelsPerEdge), with patch culling (docs/ARCHITECTURE.md).
enum class TessMode { Uniform, Adaptive };
struct MaterialSettings {
    double heightScale = 1.0;
    SurfaceKind surface = SurfaceKind::Sphere;
    int tessInner = 64;
    int tessOuter = 64;
    TessMode tessellation = TessMode::Adaptive;
    std::array<int, 2> patches{0, 0};  // U × V patches; {0, 0}: the surface's default grid
    double pixelsPerEdge = 6.0;        // adaptive mode's target triangle edge on screen
    int pomMinSamples = 8;
    int pomMaxSamples = 50;
    bool pomSoftShadows = false;
    std::array<double, 3> lightDirection{0.4, 0.5, 0.77};  // towards the light, world space
    // A triangle mesh (.obj, .gltf, .glb) drawn instead of the surface, relative to the preset's
    // folder; "" draws the surface. A path, not a number: outside the settings table.
    std::string mesh;
    bool operator==(const MaterialSettings&) const = default;
};

class Graph {
public:
    std::vector<Node> nodes;  // in file order; ids unique in a valid graph
    std::vector<Link> links;
    MaterialSettings settings;

    const Node* findNode(NodeId id) const;
    Node* findNode(NodeId id);
    NodeId nextFreeId() const;  // one more than the largest id in use (1 for an empty graph)
    // `count` unused ids for new nodes, each in [1, limits::kMaxNodeId] (the loader's range): counting
    // up from nextFreeId(), or the lowest unused ones when that would pass the limit. Empty when
    // `count` more nodes would exceed limits::kNodes (roomFor says why).
    std::vector<NodeId> newIds(std::size_t count) const;
    // Ok when `count` more nodes fit within limits::kNodes; else Limit, saying why.
    Status roomFor(std::size_t count) const;
    // With default parameters and an id from newIds; returns its id, or 0 (nothing added) when the
    // graph already holds limits::kNodes nodes.
    NodeId addNode(std::string type);
    // The parameter's value on the node, or its definition's default.
    ParamValue param(const Node& node, std::string_view name) const;
    bool operator==(const Graph&) const = default;
};

std::string_view surfaceName(SurfaceKind s);  // "sphere", ...
bool parseSurface(std::string_view name, SurfaceKind& out);
std::vector<std::string> surfaceNames();  // every surface's name, in the settings table's order
std::string_view tessModeName(TessMode m);  // "uniform", "adaptive"
bool parseTessMode(std::string_view name, TessMode& out);

}  // namespace relevo
