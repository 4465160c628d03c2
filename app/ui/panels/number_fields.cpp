#include "ui/panels/number_fields.h"

#include <cfloat>

#include <imgui.h>

namespace app {

bool dragNumber(const char* label, double& v, float speed, double lo, double hi, const char* format) {
    return ImGui::DragScalar(label, ImGuiDataType_Double, &v, speed, &lo, &hi, format, ImGuiSliderFlags_AlwaysClamp);
}

bool optionalDuration(const char* pinLabel, const char* fieldId, std::optional<double>& duration, double computed) {
    bool pinned = duration.has_value();
    bool changed = ImGui::Checkbox(pinLabel, &pinned);
    if (changed) duration = pinned ? std::optional<double>(computed > 0.0 ? computed : kDefaultPin) : std::nullopt;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-FLT_MIN);
    double shown = duration.value_or(computed);
    ImGui::BeginDisabled(!duration);
    if (dragNumber(fieldId, shown, 0.01f, kMinDuration, kDurationLimit, "%.3f s") && duration) {
        duration = shown;
        changed = true;
    }
    ImGui::EndDisabled();
    return changed;
}

}  // namespace app
