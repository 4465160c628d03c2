#include "ui/panels/velocity_panel.h"

#include <imgui.h>

#include "ui/panels/keyframe_list_panel.h"
#include "ui/panels/velocity_curves_panel.h"

namespace app {

void drawVelocityPanel(EditorState& s, const PanelRect& rect) {
    placeNextWindow(rect);
    ImGui::Begin("Velocity", nullptr, kPanelFlags);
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
