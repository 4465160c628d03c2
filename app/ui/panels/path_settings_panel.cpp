#include "ui/panels/path_settings_panel.h"

#include <string>

#include <imgui.h>

#include "campath/path_settings.h"
#include "model/document_edits.h"
#include "ui/panels/number_fields.h"
#include "ui/panels/widget_edit.h"

namespace app {
namespace {

// Set one field of the path settings (the others as the document has them).
template <typename T>
void setPathSetting(EditorState& s, T campath::PathSettings::*field, T value) {
    campath::PathSettings settings = s.document.settings;
    settings.*field = value;
    setPathSettings(s, settings);
}

template <typename Enum, std::size_t N>
void enumCombo(EditorState& s, const char* label, Enum campath::PathSettings::*field, const Enum (&values)[N]) {
    const Enum current = s.document.settings.*field;
    if (ImGui::BeginCombo(label, std::string(campath::settingName(current)).c_str())) {
        for (const Enum v : values) {
            if (ImGui::Selectable(std::string(campath::settingName(v)).c_str(), v == current) && v != current)
                setPathSetting(s, field, v);
        }
        ImGui::EndCombo();
    }
}

}  // namespace

void drawPathSettingsContent(EditorState& s) {
    campath::PathSettings settings = s.document.settings;
    ImGui::PushItemFlag(ImGuiItemFlags_LiveEditOnInputScalar, false);
    ImGui::PushItemWidth(-labelColumn({"ease fraction", "speed profile", "tangent mode", "view interpolation",
                                       "arc length", "table samples", "tension", "end tangents"}));
    const double lo = 0.0, hi = 0.5;
    const bool easeChanged = ImGui::DragScalar("ease fraction", ImGuiDataType_Double, &settings.easeFraction, 0.002f,
                                               &lo, &hi, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    applyWidgetEdit(s, easeChanged, [&] { setPathSetting(s, &campath::PathSettings::easeFraction, settings.easeFraction); });
    enumCombo(s, "speed profile", &campath::PathSettings::speedProfile,
              {campath::SpeedProfile::Linear, campath::SpeedProfile::Sine});
    enumCombo(s, "tangent mode", &campath::PathSettings::tangentMode,
              {campath::TangentMode::View, campath::TangentMode::CatmullRom});
    enumCombo(s, "view interpolation", &campath::PathSettings::viewInterpolation,
              {campath::ViewInterpolation::Slerp, campath::ViewInterpolation::Smooth,
               campath::ViewInterpolation::LookAt});
    enumCombo(s, "arc length", &campath::PathSettings::arcLength,
              {campath::ArcLengthMethod::Accurate, campath::ArcLengthMethod::Table});
    if (s.document.settings.arcLength == campath::ArcLengthMethod::Table) {
        const bool changed = ImGui::DragInt("table samples", &settings.arcLengthSamples, 0.5f, 1, 1000, "%d",
                                            ImGuiSliderFlags_AlwaysClamp);
        applyWidgetEdit(s, changed,
                        [&] { setPathSetting(s, &campath::PathSettings::arcLengthSamples, settings.arcLengthSamples); });
    }
    ImGui::BeginDisabled(s.document.settings.tangentMode != campath::TangentMode::CatmullRom);
    const double tLo = -1.0, tHi = 1.0;
    const bool tensionChanged = ImGui::SliderScalar("tension", ImGuiDataType_Double, &settings.tension, &tLo, &tHi,
                                                    "%.2f", ImGuiSliderFlags_AlwaysClamp);
    applyWidgetEdit(s, tensionChanged, [&] { setPathSetting(s, &campath::PathSettings::tension, settings.tension); });
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Kochanek-Bartels tension of catmullRom tangents: 0 plain, 1 zero tangents, -1 doubled");
    applyWidgetEdit(s, ImGui::Checkbox("closed loop", &settings.closed),
                    [&] { setPathSetting(s, &campath::PathSettings::closed, settings.closed); });
    applyWidgetEdit(s, optionalDuration(s, "total duration", "##total duration", settings.duration, s.path.duration()),
                    [&] { setPathSetting(s, &campath::PathSettings::duration, settings.duration); });
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Total duration, holds included; set, the free velocities are scaled to reach it");
    // Last, so the rows above keep their places (GUI tests click them).
    ImGui::BeginDisabled(s.document.settings.tangentMode != campath::TangentMode::CatmullRom || s.document.settings.closed);
    enumCombo(s, "end tangents", &campath::PathSettings::endTangents,
              {campath::EndTangents::Chord, campath::EndTangents::Reflected});
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Tangents at the first and last key of an open catmullRom path: chord (towards the neighbour) "
                          "or reflected (the neighbour's tangent mirrored about the end chord: stays on a circle)");
    ImGui::PopItemWidth();
    ImGui::PopItemFlag();
}

}  // namespace app
