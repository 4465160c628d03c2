#include "ui/panels/keyframe_sheet_panel.h"

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <optional>

#include <imgui.h>

#include "campath/path_settings.h"
#include "campath/tangents.h"
#include "model/document_edits.h"
#include "ui/panels/widget_edit.h"

namespace app {
namespace {

// Range limits of the editable fields.
constexpr double kCoordinateLimit = 1e5;
constexpr double kVelocityLimit = 1e4;
constexpr double kTangentLimit = 1e4;
constexpr double kMinDuration = 1e-3;    // seconds: a pinned segment or total duration
constexpr double kDurationLimit = 1e6;   // seconds: durations and holds
// A new pin's duration when the segment has none to start from (length 0, never arrives).
constexpr double kDefaultPin = 1.0;

// Clamp a typed value into [lo, hi]; when it was outside, say so in the status bar
// ("fov: value clamped to 179 deg"). Dragging never leaves the range; typing can.
void clampTyped(EditorState& s, const char* label, double& v, double lo, double hi, const char* unit) {
    if (!(v < lo) && !(v > hi)) return;
    v = v < lo ? lo : hi;
    char text[128];
    const char* name = label[0] == '#' ? "value" : label;
    std::snprintf(text, sizeof text, "%s: value clamped to %g%s%s", name, v, unit[0] ? " " : "", unit);
    s.statusMessage = text;
}

// Typed values apply on Enter, Tab or when the field loses focus, not on every keystroke
// (ImGuiItemFlags_LiveEditOnInputScalar off, pushed by the sheet); drags apply live.
bool dragVector(EditorState& s, const char* label, glm::dvec3& v) {
    const double lo = -kCoordinateLimit, hi = kCoordinateLimit;
    const bool changed = ImGui::DragScalarN(label, ImGuiDataType_Double, &v.x, 3, 0.05f, &lo, &hi, "%.3f",
                                            ImGuiSliderFlags_ClampZeroRange);
    if (changed)
        for (int c = 0; c < 3; ++c) clampTyped(s, label, v[c], lo, hi, "");
    return changed;
}

bool dragNumber(EditorState& s, const char* label, double& v, float speed, double lo, double hi, const char* format,
                const char* unit = "") {
    const bool changed =
        ImGui::DragScalar(label, ImGuiDataType_Double, &v, speed, &lo, &hi, format, ImGuiSliderFlags_ClampZeroRange);
    if (changed) clampTyped(s, label, v, lo, hi, unit);
    return changed;
}

// Width of the label column: the longest of `labels` at the current font size, plus the gap
// between a field and its label, so no label is clipped ("tangent lengt").
float labelColumn(std::initializer_list<const char*> labels) {
    float widest = 0.0f;
    for (const char* l : labels) widest = std::max(widest, ImGui::CalcTextSize(l).x);
    return widest + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::GetStyle().WindowPadding.x;
}

void navigationRow(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    const bool has = !keys.empty();
    ImGui::BeginDisabled(!has || keys.current() == 0);
    if (ImGui::Button("|<")) stepSelection(s, KeyStep::First);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("First keyframe (Home)");
    ImGui::SameLine();
    if (ImGui::Button("<")) stepSelection(s, KeyStep::Previous);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Previous keyframe (Page Up)");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!has || keys.current() + 1 >= keys.size());
    if (ImGui::Button(">")) stepSelection(s, KeyStep::Next);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Next keyframe (Page Down)");
    ImGui::SameLine();
    if (ImGui::Button(">|")) stepSelection(s, KeyStep::Last);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Last keyframe (End)");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(keys.size() < 2);
    if (ImGui::Button("Insert")) insertKeyframeOnPath(s);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Insert a key on the path, halfway (in time) along the segment after the current one (Insert)");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Insert empty")) insertEmptyKeyframe(s);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The thesis' Insert: an all-zero keyframe at the origin (flagged until set)");
    ImGui::SameLine();
    ImGui::BeginDisabled(!has);
    if (ImGui::Button("Delete")) deleteCurrentKeyframe(s);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Delete the current keyframe (Delete)");
    ImGui::EndDisabled();
}

// A "pin" checkbox and a seconds field for an optional duration: unpinned, the field shows
// `computed` greyed; checking the box pins `computed` (or kDefaultPin when that is 0).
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

// The current key's segment duration (pinned or computed) and its hold.
void timingFields(EditorState& s, std::size_t i, campath::Keyframe& k, const std::function<void()>& apply) {
    const bool hasSegment = i < s.path.segmentCount();
    ImGui::BeginDisabled(!hasSegment && !k.duration);  // a pin left on an open path's last key can be cleared
    const double computed = hasSegment ? s.path.segment(i).duration : 0.0;
    applyWidgetEdit(s, optionalDuration(s, "pin duration", "##segment duration", k.duration, computed), apply);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(hasSegment ? "Duration of the segment to the next key; pinned, the velocities are solved for it"
                                     : "The last key of an open path has no segment after it");
    ImGui::EndDisabled();
    if (hasSegment && k.duration && !s.path.segment(i).pinned)
        ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "  the pinned duration cannot hold: the velocities are used");
    applyWidgetEdit(s, dragNumber(s, "hold", k.hold, 0.01f, 0.0, kDurationLimit, "%.3f s", "s"), apply);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Rest at this key: arrive at speed 0, stay, leave from speed 0");
}

void keyFields(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    const std::size_t i = keys.current();
    campath::Keyframe k = keys[i];
    const auto apply = [&] { setKeyframe(s, i, k); };
    ImGui::PushItemWidth(-labelColumn({"position", "look at", "velocity", "tangent length", "fov", "roll", "hold"}));
    applyWidgetEdit(s, dragVector(s, "position", k.position), apply);
    applyWidgetEdit(s, dragVector(s, "look at", k.lookAt), apply);
    applyWidgetEdit(s, dragNumber(s, "velocity", k.velocity, 0.02f, 0.0, kVelocityLimit, "%.3f u/s", "u/s"), apply);
    applyWidgetEdit(s, dragNumber(s, "tangent length", k.tangentLength, 0.05f, 0.0, kTangentLimit, "%.3f"), apply);
    applyWidgetEdit(s, dragNumber(s, "fov", k.fov, 0.2f, 1.0, 179.0, "%.1f deg", "deg"), apply);
    applyWidgetEdit(s, dragNumber(s, "roll", k.roll, 0.5f, -3600.0, 3600.0, "%.1f deg", "deg"), apply);
    timingFields(s, i, k, apply);
    ImGui::PopItemWidth();
    ImGui::TextDisabled("look distance %.3f", campath::lookDistance(keys[i]));
    ImGui::SameLine();
    if (ImGui::SmallButton("From view (Ctrl+U)")) updateKeyframeFromView(s);
}

void segmentLine(const EditorState& s, const char* label, std::size_t segment) {
    if (segment >= s.path.segmentCount()) {
        ImGui::TextDisabled("%s: none", label);
        return;
    }
    const campath::SegmentInfo info = s.path.segment(segment);
    ImGui::Text("%s: length %.3f, duration %.3f s", label, info.length, info.duration);
    if (info.neverArrives) ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "  both velocities 0: the camera never arrives");
    if (info.ambiguousTurn)
        ImGui::TextColored(ImVec4(1, 0.75f, 0.25f, 1), "  view turns %.1f deg: ambiguous direction", info.viewTurnDegrees);
}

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

void settingsSection(EditorState& s) {
    campath::PathSettings settings = s.document.settings;
    ImGui::PushItemWidth(-labelColumn({"ease fraction", "speed profile", "tangent mode", "view interpolation",
                                       "arc length", "table samples", "tension"}));
    const double lo = 0.0, hi = 0.5;
    const bool easeChanged = ImGui::DragScalar("ease fraction", ImGuiDataType_Double, &settings.easeFraction, 0.002f,
                                               &lo, &hi, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    applyWidgetEdit(s, easeChanged, [&] { setPathSetting(s, &campath::PathSettings::easeFraction, settings.easeFraction); });
    enumCombo(s, "speed profile", &campath::PathSettings::speedProfile,
              {campath::SpeedProfile::Linear, campath::SpeedProfile::Sine});
    enumCombo(s, "tangent mode", &campath::PathSettings::tangentMode,
              {campath::TangentMode::View, campath::TangentMode::CatmullRom});
    enumCombo(s, "view interpolation", &campath::PathSettings::viewInterpolation,
              {campath::ViewInterpolation::Slerp, campath::ViewInterpolation::Smooth});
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
    ImGui::PopItemWidth();
}

}  // namespace

void drawKeyframeSheetPanel(EditorState& s, const PanelRect& rect) {
    placeNextWindow(rect);
    ImGui::Begin("Keyframe", nullptr, kPanelFlags);
    const campath::KeyframeList& keys = s.document.keyframes;
    // Typed values apply on Enter / Tab / focus loss, whatever Dear ImGui's default.
    ImGui::PushItemFlag(ImGuiItemFlags_LiveEditOnInputScalar, false);
    if (keys.empty()) ImGui::TextUnformatted("No keyframes");
    else ImGui::Text("Keyframe %zu of %zu", keys.current() + 1, keys.size());
    navigationRow(s);
    ImGui::Separator();
    if (!keys.empty()) {
        keyFields(s);
        ImGui::Separator();
        const std::size_t i = keys.current();
        if (i > 0) segmentLine(s, "segment before", i - 1);
        else ImGui::TextDisabled("segment before: none");
        segmentLine(s, "segment after", i);
        ImGui::Text("time at key %.3f s of %.3f s", s.path.keyframeTime(i), s.path.duration());
    } else {
        ImGui::TextWrapped("Fly the camera (right mouse + W/A/S/D) and press Ctrl+N to add a keyframe.");
    }
    ImGui::Spacing();
    if (ImGui::CollapsingHeader("Path settings", ImGuiTreeNodeFlags_DefaultOpen)) settingsSection(s);
    ImGui::PopItemFlag();
    ImGui::End();
}

}  // namespace app
