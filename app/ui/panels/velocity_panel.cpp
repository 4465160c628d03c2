#include "ui/panels/velocity_panel.h"

#include <imgui.h>

#include "ui/panels/keyframe_list_panel.h"
#include "ui/panels/velocity_curves_panel.h"

namespace app {

void drawVelocityPanel(EditorState& s, const PanelRect& rect) {
    placeNextWindow(rect);
    // No border: its anti-aliased fringe would reach into the status bar below, whose text changes
    // every frame, and GuiRenderer could then never keep this panel's pixels.
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin("Velocity", nullptr, kPanelFlags);
    ImGui::PopStyleVar();
    if (ImGui::BeginTabBar("##bottom tabs")) {
        if (ImGui::BeginTabItem("Velocity curves")) {
            drawVelocityCurvesContent(s);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Keyframe list")) {
            drawKeyframeListContent(s);
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    ImGui::End();
}

}  // namespace app
