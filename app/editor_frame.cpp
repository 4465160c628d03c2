#include "editor_frame.h"

#include <imgui.h>

#include "export_dialog.h"
#include "file_actions.h"
#include "keyframe_sheet_panel.h"
#include "main_menu.h"
#include "panel_layout.h"
#include "recovery_prompt.h"
#include "render_dialog.h"
#include "shortcuts.h"
#include "status_bar.h"
#include "toolbar_panel.h"
#include "velocity_panel.h"
#include "viewport_panel.h"

namespace app {

void buildEditorFrame(EditorState& s, double seconds) {
    handleShortcuts(s);
    advancePlayback(s.playback, seconds, s.path.duration());

    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float menuHeight = drawMainMenu(s);
    clampPanelSizes(s.config, display);
    const PanelLayout layout = computeLayout(s.config, display, menuHeight);
    drawToolbarPanel(s, layout.toolbar);
    drawViewportPanel(s, layout.viewport, seconds);
    drawKeyframeSheetPanel(s, layout.sheet);
    drawVelocityPanel(s, layout.velocity);
    drawStatusBar(s, layout.status);
    if (drawSplitters(s.config, layout, display) && !s.automated) saveConfig(s.config);
    drawShortcutsWindow(s);
    drawFileDialogs(s);
    drawRecoveryPrompt(s);
    drawExportDialog(s);
    drawRenderDialog(s);
}

}  // namespace app
