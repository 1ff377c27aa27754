// JSON material presets: loading with a diagnostic (JSON pointer) for every problem, canonical saving
// (load → save → load gives identical bytes) and atomic writes.
#pragma once
#include <map>
#include <set>
#include <optional>
#include <string>
#include <string_view>

#include "core/atomic_file.h"
#include "core/diagnostic.h"
#include "core/graph.h"

namespace relevo {

inline constexpr std::string_view kPresetFormat = "relevo-material";
inline constexpr int kPresetVersion = 1;

// Editor-only state, kept apart from the material.
struct EditorState {
    std::map<NodeId, std::array<double, 2>> nodePositions;  // canvas units
    std::set<NodeId> collapsed;                              // drawn as their title bar alone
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
