#include "ui/editor_frame.h"

#include <imgui.h>

#include "ui/dialogs/export_dialog.h"
#include "ui/dialogs/file_actions.h"
#include "ui/panels/keyframe_sheet_panel.h"
#include "ui/panels/main_menu.h"
#include "ui/panels/panel_layout.h"
#include "ui/dialogs/recovery_prompt.h"
#include "ui/dialogs/render_dialog.h"
#include "ui/shortcuts.h"
#include "ui/panels/status_bar.h"
#include "ui/panels/toolbar_panel.h"
#include "ui/panels/velocity_panel.h"
#include "ui/panels/viewport_panel.h"

namespace app {

void buildEditorFrame(EditorState& s, EditorUi& ui, double seconds) {
    handleShortcuts(s, ui);
    advancePlayback(s.playback, seconds, s.path.duration());

    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float menuHeight = drawMainMenu(s, ui);
    clampPanelSizes(s.config, display);
    const PanelLayout layout = computeLayout(s.config, display, menuHeight);
    drawToolbarPanel(s, layout.toolbar);
    drawViewportPanel(s, layout.viewport, seconds);
    drawKeyframeSheetPanel(s, layout.sheet);
    drawVelocityPanel(s, layout.velocity);
    drawStatusBar(s, layout.status);
    if (drawSplitters(s.config, layout, display) && !s.automated) saveConfig(s.config);
    drawShortcutsWindow(ui);
    drawFileDialogs(s, ui.files);
    drawRecoveryPrompt(s, ui.autosave, ui.files);
    drawExportDialog(s, ui.exportDialog);
    drawRenderDialog(s, ui.renderDialog);
}

}  // namespace app
