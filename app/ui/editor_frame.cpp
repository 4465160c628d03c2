#include "ui/editor_frame.h"

#include <imgui.h>
#include <imgui_internal.h>

#include "ui/dialogs/export_dialog.h"
#include "ui/dialogs/file_actions.h"
#include "ui/dialogs/recovery_prompt.h"
#include "ui/dialogs/render_dialog.h"
#include "ui/dock_layout.h"
#include "ui/editor_window.h"
#include "ui/panels/keyframe_list_panel.h"
#include "ui/panels/keyframe_sheet_panel.h"
#include "ui/panels/main_menu.h"
#include "ui/panels/path_settings_panel.h"
#include "ui/panels/status_bar.h"
#include "ui/panels/toolbar_panel.h"
#include "ui/panels/timeline_panel.h"
#include "ui/panels/velocity_curves_panel.h"
#include "ui/panels/viewport_panel.h"
#include "ui/shortcuts.h"

namespace app {
namespace {

// Flags of the fixed strips (toolbar, status bar) and of the dock space's host window.
constexpr ImGuiWindowFlags kStripFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoDocking;
constexpr ImGuiWindowFlags kHostFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                        ImGuiWindowFlags_NoDocking | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                        ImGuiWindowFlags_NoNavFocus | ImGuiWindowFlags_NoBackground |
                                        ImGuiWindowFlags_NoSavedSettings;

// A strip along an edge of the window (below the menu bar or at the bottom), `padding` inside.
template <typename Draw>
void strip(const char* name, ImGuiDir edge, ImVec2 padding, EditorState& s, Draw draw) {
    const float height = ImGui::GetFrameHeight() + 2.0f * padding.y;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, padding);
    const bool open = ImGui::BeginViewportSideBar(name, ImGui::GetMainViewport(), edge, height, kStripFlags);
    ImGui::PopStyleVar();
    if (open) draw(s);
    ImGui::End();
}

// The dock space over what the menu bar and the strips leave of the window (this frame's sizes:
// ImGui's WorkPos would be the last frame's). Builds the default layout first when the dock space
// has none (first start, no layout.ini) or `reset` is set.
void dockSpace(bool& reset) {
    ImGuiViewportP* viewport = static_cast<ImGuiViewportP*>(ImGui::GetMainViewport());
    const ImRect area = viewport->GetBuildWorkRect();
    const ImGuiID id = dockSpaceId();
    if (reset || !ImGui::DockBuilderGetNode(id)) {
        buildDefaultLayout(id, area.GetSize());
        reset = false;
    }
    ImGui::SetNextWindowPos(area.Min);
    ImGui::SetNextWindowSize(area.GetSize());
    ImGui::SetNextWindowViewport(viewport->ID);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("##dock host", nullptr, kHostFlags);
    ImGui::PopStyleVar(3);
    ImGui::DockSpace(id, ImVec2(0, 0), ImGuiDockNodeFlags_None);
    ImGui::End();
}

// True when `window` floats (alone, or in a dock node of its own that is not part of the dock
// space), as the last frame had it. Not DockIsActive: ImGui clears that for a window alone in a
// node of the dock space, and such a panel's opaque background (drawn over the cleared frame in
// the same colour) cost llvmpipe ~350,000 blended pixels per frame at 1280x720 (README).
bool floatingWindow(const ImGuiWindow* window) {
    if (!window) return false;  // first frame: the default layout docks it
    if (!window->DockNode) return true;
    return !ImGui::DockNodeGetRootNode(window->DockNode)->IsDockSpace();
}

// Begin a dockable panel window (End is the caller's). Docked, it draws no background (the frame
// is cleared to kPanelBackground); floating, it may be over the 3D view and gets an opaque one.
// False when its content is not shown (collapsed, or a tab behind another).
bool beginPanel(const char* name, bool& open, ImGuiWindowFlags flags = 0) {
    const bool floating = floatingWindow(ImGui::FindWindowByName(name));
    if (floating)
        ImGui::PushStyleColor(ImGuiCol_WindowBg,
                              ImVec4(kPanelBackground[0], kPanelBackground[1], kPanelBackground[2], kPanelBackground[3]));
    const bool shown = ImGui::Begin(name, &open, flags);
    if (floating) ImGui::PopStyleColor();
    return shown;
}

// A panel that draws `content` into its window while it is open.
template <typename Content>
void panel(const char* name, bool& open, EditorState& s, Content content) {
    if (!open) return;
    if (beginPanel(name, open)) content(s);
    ImGui::End();
}

void viewportPanel(EditorState& s, double seconds) {
    bool& open = s.config.panels.viewport;
    hideViewport(s);  // until its content is drawn this frame
    if (!open) return;
    // No padding, no border over the image's edges and no scrolling: the 3D image fills the
    // content region, the wheel is the fly speed's.
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    const bool shown = beginPanel(kViewportWindow, open,
                                  ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                                      ImGuiWindowFlags_NoBackground);
    ImGui::PopStyleVar(2);
    if (shown) drawViewportContent(s, seconds);
    ImGui::End();
}

}  // namespace

void buildEditorFrame(EditorState& s, EditorUi& ui, double seconds) {
    handleShortcuts(s, ui);
    advancePlayback(s.playback, seconds, s.path.duration());

    drawMainMenu(s, ui);
    strip("##toolbar", ImGuiDir_Up, ImVec2(6, 5), s, drawToolbarContent);
    strip("##status", ImGuiDir_Down, ImVec2(6, 2), s, drawStatusBarContent);
    dockSpace(ui.resetLayout);
    PanelVisibility& open = s.config.panels;
    viewportPanel(s, seconds);
    panel(kSheetWindow, open.sheet, s, drawKeyframeSheetContent);
    panel(kKeyframeListWindow, open.keyframes, s, drawKeyframeListContent);
    panel(kPathSettingsWindow, open.settings, s, drawPathSettingsContent);
    // (the timeline before the velocity panel: the last one begun takes the focus at the start)
    if (open.timeline) {
        if (beginPanel(kTimelineWindow, open.timeline, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse))
            drawTimelineContent(s, ui.exportDialog.fps);
        ImGui::End();
    }
    panel(kVelocityWindow, open.velocity, s, drawVelocityCurvesContent);
    drawShortcutsWindow(ui);
    drawFileDialogs(s, ui.files);
    drawRecoveryPrompt(s, ui.autosave, ui.files);
    drawExportDialog(s, ui.exportDialog);
    drawRenderDialog(s, ui.renderDialog);
    drawTransformDialog(s, ui.transformDialog);
}

}  // namespace app
