// Values in scripts: a node parameter's value from JSON, shaped by its definition (set_param, expect).
#pragma once
#include <optional>

#include <nlohmann/json.hpp>

#include "core/node_def.h"

namespace relevo::editor {

// A number, [x, y(, z)], an enum's name or index, or a string, as the parameter's type takes it; one
// number for every component of a generic input's value. nullopt when it does not fit.
std::optional<ParamValue> paramFromJson(const ParamDef& def, const nlohmann::json& j);

}  // namespace relevo::editor
