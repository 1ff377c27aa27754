// A parameter value from JSON.
#include "app/editor/script/script_values.h"

namespace relevo::editor {

std::optional<ParamValue> paramFromJson(const ParamDef& def, const nlohmann::json& j) {
    ParamValue v;
    v.type = def.type;
    const int n = componentCount(def.type);
    if (def.type == ParamType::String) {
        if (!j.is_string()) return std::nullopt;
        v.text = j.get<std::string>();
        return v;
    }
    if (def.type == ParamType::Enum && j.is_string()) {
        for (std::size_t i = 0; i < def.enumNames.size(); ++i)
            if (def.enumNames[i] == j.get<std::string>()) {
                v.number[0] = double(i);
                return v;
            }
        return std::nullopt;
    }
    if ((n == 1 || (def.inputValue && def.type == ParamType::Vec3)) && j.is_number()) {  // a generic input's value: one number
        v.number.fill(0.0);
        for (int i = 0; i < n; ++i) v.number[static_cast<std::size_t>(i)] = j.get<double>();
        return v;
    }
    if (j.is_array() && static_cast<int>(j.size()) == n) {
        for (int i = 0; i < n; ++i) {
            if (!j[static_cast<std::size_t>(i)].is_number()) return std::nullopt;
            v.number[static_cast<std::size_t>(i)] = j[static_cast<std::size_t>(i)].get<double>();
        }
        return v;
    }
    return std::nullopt;
}

}  // namespace relevo::editor
