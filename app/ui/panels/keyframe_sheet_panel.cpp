#include "ui/panels/keyframe_sheet_panel.h"

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <functional>
#include <optional>

#include <imgui.h>

#include "campath/tangents.h"
#include "model/document_edits.h"
#include "ui/panels/number_fields.h"
#include "ui/panels/widget_edit.h"

namespace app {
namespace {

// Range limits of the editable fields.
constexpr double kCoordinateLimit = 1e5;
constexpr double kVelocityLimit = 1e4;
constexpr double kTangentLimit = 1e4;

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

}  // namespace

void drawKeyframeSheetContent(EditorState& s) {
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
    ImGui::PopItemFlag();
}

}  // namespace app
