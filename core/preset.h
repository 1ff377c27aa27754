// JSON material presets: loading with a diagnostic (JSON pointer) for every problem, canonical saving
// (load → save → load gives identical bytes) and atomic writes.
#pragma once
#include <array>
#include <map>
#include <set>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/atomic_file.h"
#include "core/diagnostic.h"
#include "core/graph.h"

namespace relevo {

inline constexpr std::string_view kPresetFormat = "relevo-material";
inline constexpr int kPresetVersion = 1;

// A titled, coloured box on the canvas behind the nodes it holds (Blender's frame): moving it moves
// the nodes inside it.
struct CanvasFrame {
    std::string title = "Frame";
    std::array<double, 3> color{0.35, 0.45, 0.6};  // linear RGB in [0, 1]
    std::array<double, 4> rect{0, 0, 0, 0};         // x0, y0, x1, y1 in canvas units, x0 < x1, y0 < y1
    bool operator==(const CanvasFrame&) const = default;
};

// A node group (Blender's, without sharing between instances): a named set of nodes the canvas shows as
// one box with the group's inputs and outputs, and opens to edit inside. The graph itself stays flat, so
// validation, evaluation, generated code and exports see the same nodes grouped or not: a group is
// exported flattened by construction (core/node_groups.h).
struct NodeGroup {
    std::string name = "Group";
    std::set<NodeId> nodes;       // in at most one group each
    std::vector<PinRef> inputs;   // member inputs the box shows even with no link from outside
    std::vector<PinRef> outputs;  // member outputs it shows even with no link to outside
    bool operator==(const NodeGroup&) const = default;
};

// Editor-only state, kept apart from the material.
struct EditorState {
    std::map<NodeId, std::array<double, 2>> nodePositions;  // canvas units
    std::set<NodeId> collapsed;                              // drawn as their title bar alone
    std::vector<CanvasFrame> frames;                         // drawn in this order, behind the nodes
    std::vector<NodeGroup> groups;                           // disjoint
    std::array<double, 2> pan{0.0, 0.0};
    double zoom = 1.0;
    bool operator==(const EditorState&) const = default;
};

struct Preset {
    std::string description;
    Graph graph;
    EditorState editor;
    bool operator==(const Preset&) const = default;
};

struct PresetLoad {
    std::optional<Preset> preset;  // set unless there were errors
    Diagnostics diagnostics;       // each with file and JSON pointer
};

// Parses preset text; fileName only labels diagnostics. Graph-level problems (cycles, type
// mismatches, missing inputs) are validate()'s job: a preset that has them still loads, so the
// editor can open it and the user can fix it.
PresetLoad parsePreset(std::string_view text, const std::string& fileName);
PresetLoad loadPresetFile(const std::string& path);

std::string serializePreset(const Preset& preset);  // canonical: fixed key order, every parameter written
Status savePresetFile(const Preset& preset, const std::string& path, const AtomicWriteHooks& hooks = {});

}  // namespace relevo
