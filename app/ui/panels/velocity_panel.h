#pragma once
#include "model/editor_state.h"
#include "ui/panels/panel_layout.h"

namespace app {

// The bottom panel until the panels dock (issue 14): in its fixed window, a tab with the velocity
// curves (velocity_curves_panel.h) and a tab with the keyframe list (keyframe_list_panel.h).
void drawVelocityPanel(EditorState& state, const PanelRect& rect);

}  // namespace app
