#include "ui/panels/keyframe_list_panel.h"

#include <cstdio>

#include <imgui.h>

#include "model/document_edits.h"

namespace app {

void drawKeyframeListContent(EditorState& s) {
    const campath::KeyframeList& keys = s.document.keyframes;
    if (keys.empty()) {
        ImGui::TextDisabled("No keyframes");
        return;
    }
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable("##keys", 3, flags)) return;
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("key");
    ImGui::TableSetupColumn("time (s)");
    ImGui::TableSetupColumn("velocity (u/s)");
    ImGui::TableHeadersRow();
    std::size_t clicked = campath::KeyframeList::npos;
    // Only the rows in view are submitted (ImGuiListClipper): cheap with many keys.
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(keys.size()));
    while (clipper.Step()) {
        for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
            const std::size_t i = static_cast<std::size_t>(row);
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            char label[32];
            std::snprintf(label, sizeof label, "%zu", i + 1);
            if (ImGui::Selectable(label, i == keys.current(), ImGuiSelectableFlags_SpanAllColumns)) clicked = i;
            ImGui::TableNextColumn();
            if (i < s.path.keyframeCount()) ImGui::Text("%.3f", s.path.keyframeTime(i));
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", keys[i].velocity);
        }
    }
    ImGui::EndTable();
    if (clicked != campath::KeyframeList::npos) selectKeyframe(s, clicked);
}

}  // namespace app
