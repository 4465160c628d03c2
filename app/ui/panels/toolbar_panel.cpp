#include "ui/panels/toolbar_panel.h"

#include <imgui.h>

#include "model/document_edits.h"

namespace app {

void drawToolbarContent(EditorState& s) {
    const double duration = s.path.duration();
    Playback& p = s.playback;
    if (ImGui::Button(p.playing ? "Pause" : "Play", ImVec2(56, 0))) togglePlay(p, duration);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Play / pause (Space)");
    ImGui::SameLine();
    if (ImGui::Button("Stop")) stopPlayback(p);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Stop and go back to t = 0");
    ImGui::SameLine();
    ImGui::Checkbox("Loop", &p.loop);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - 700.0f));
    double t = p.time;
    const double zero = 0.0, end = duration > 0.0 ? duration : 1.0;
    if (ImGui::SliderScalar("##time", ImGuiDataType_Double, &t, &zero, &end, "", ImGuiSliderFlags_AlwaysClamp))
        p.time = std::min(t, duration);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Scrub the animation time");
    ImGui::SameLine();
    ImGui::Text("%7.2f / %.2f s", p.time, duration);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    const double rateLo = 0.05, rateHi = 20.0;
    ImGui::DragScalar("rate", ImGuiDataType_Double, &p.rate, 0.01f, &rateLo, &rateHi, "x%.2f", ImGuiSliderFlags_AlwaysClamp);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    const double speedLo = kMinFlySpeed, speedHi = kMaxFlySpeed;
    ImGui::DragScalar("fly speed", ImGuiDataType_Double, &s.camera.speed, 0.05f, &speedLo, &speedHi, "%.2f",
                      ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Free camera speed, units/s (Shift+wheel over the view)");
    ImGui::SameLine();
    ImGui::Checkbox("Look through path camera", &s.view.lookThroughPathCamera);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the animation as the path camera sees it (V)");
    ImGui::SameLine();
    if (ImGui::Button("+ Key")) insertKeyframeFromView(s);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Insert a keyframe from the view after the current one (Ctrl+N)");
}

}  // namespace app
