// The numeric parameter widgets (app/editor/param_widgets.h).
#include "app/editor/param_widgets.h"

#include <imgui.h>

#include <algorithm>

namespace relevo::editor {

bool numericParamWidget(const char* label, const ParamDef& pd, ParamValue& v, int components, bool compact) {
    const double lo = pd.min, hi = pd.max;
    switch (pd.type) {
        case ParamType::Float:
            if (hi - lo <= 100.0)
                return ImGui::SliderScalar(label, ImGuiDataType_Double, &v.number[0], &lo, &hi, "%.4g", ImGuiSliderFlags_AlwaysClamp);
            return ImGui::DragScalar(label, ImGuiDataType_Double, &v.number[0], 0.01f, &lo, &hi, "%.4g", ImGuiSliderFlags_AlwaysClamp);
        case ParamType::Int: {
            int x = v.asInt();
            const int ilo = static_cast<int>(lo), ihi = static_cast<int>(hi);
            const bool changed = ihi - ilo <= 64 ? ImGui::SliderInt(label, &x, ilo, ihi, "%d", ImGuiSliderFlags_AlwaysClamp)
                                                 : ImGui::DragInt(label, &x, 0.2f, ilo, ihi, "%d", ImGuiSliderFlags_AlwaysClamp);
            v.number[0] = x;
            return changed;
        }
        case ParamType::Vec2:
        case ParamType::Vec3: {
            const int full = componentCount(pd.type);
            const int shown = components > 0 ? std::min(components, full) : full;
            const bool changed = ImGui::DragScalarN(label, ImGuiDataType_Double, v.number.data(), shown, 0.01f, &lo, &hi, "%.3g",
                                                    ImGuiSliderFlags_AlwaysClamp);
            if (changed && shown == 1)
                for (int i = 1; i < full; ++i) v.number[static_cast<std::size_t>(i)] = v.number[0];
            return changed;
        }
        case ParamType::Color: {
            float c[3] = {static_cast<float>(v.number[0]), static_cast<float>(v.number[1]), static_cast<float>(v.number[2])};
            const bool changed = ImGui::ColorEdit3(label, c, ImGuiColorEditFlags_Float | (compact ? ImGuiColorEditFlags_NoInputs : 0));
            for (int i = 0; i < 3; ++i) v.number[static_cast<std::size_t>(i)] = std::clamp(double(c[i]), 0.0, 1.0);
            return changed;
        }
        case ParamType::Enum: {
            const int current = v.asInt();
            const char* preview =
                current >= 0 && current < static_cast<int>(pd.enumNames.size()) ? pd.enumNames[static_cast<std::size_t>(current)].c_str() : "?";
            bool changed = false;
            if (ImGui::BeginCombo(label, preview)) {
                for (std::size_t i = 0; i < pd.enumNames.size(); ++i)
                    if (ImGui::Selectable(pd.enumNames[i].c_str(), static_cast<int>(i) == current)) {
                        v.number[0] = double(i);
                        changed = true;
                    }
                ImGui::EndCombo();
            }
            return changed;
        }
        case ParamType::String: return false;
    }
    return false;
}

}  // namespace relevo::editor
