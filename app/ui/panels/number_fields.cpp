#include "ui/panels/number_fields.h"

#include <algorithm>
#include <cfloat>
#include <cstdio>

#include <imgui.h>

namespace app {

void clampTyped(EditorState& s, const char* label, double& v, double lo, double hi, const char* unit) {
    if (!(v < lo) && !(v > hi)) return;
    v = v < lo ? lo : hi;
    char text[128];
    const char* name = label[0] == '#' ? "value" : label;
    std::snprintf(text, sizeof text, "%s: value clamped to %g%s%s", name, v, unit[0] ? " " : "", unit);
    s.statusMessage = text;
}

bool dragNumber(EditorState& s, const char* label, double& v, float speed, double lo, double hi, const char* format,
                const char* unit) {
    const bool changed =
        ImGui::DragScalar(label, ImGuiDataType_Double, &v, speed, &lo, &hi, format, ImGuiSliderFlags_ClampZeroRange);
    if (changed) clampTyped(s, label, v, lo, hi, unit);
    return changed;
}

bool optionalDuration(EditorState& s, const char* pinLabel, const char* fieldId, std::optional<double>& duration,
                      double computed) {
    bool pinned = duration.has_value();
    bool changed = ImGui::Checkbox(pinLabel, &pinned);
    if (changed) duration = pinned ? std::optional<double>(computed > 0.0 ? computed : kDefaultPin) : std::nullopt;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-FLT_MIN);
    double shown = duration.value_or(computed);
    ImGui::BeginDisabled(!duration);
    if (dragNumber(s, fieldId, shown, 0.01f, kMinDuration, kDurationLimit, "%.3f s", "s") && duration) {
        duration = shown;
        changed = true;
    }
    ImGui::EndDisabled();
    return changed;
}

float labelColumn(std::initializer_list<const char*> labels) {
    float widest = 0.0f;
    for (const char* l : labels) widest = std::max(widest, ImGui::CalcTextSize(l).x);
    return widest + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::GetStyle().WindowPadding.x;
}

}  // namespace app
