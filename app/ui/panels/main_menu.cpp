#include "ui/panels/main_menu.h"

#include <filesystem>
#include <string>

#include <imgui.h>

#include "model/document_edits.h"
#include "model/keyframe_field.h"
#include "model/point_pick.h"
#include "model/selection_edits.h"
#include "model/view_framing.h"
#include "ui/dock_layout.h"
#include "ui/panels/scene_panel.h"
#include "ui/system_clipboard.h"

namespace app {
namespace {

void fileMenu(EditorState& s, EditorUi& ui) {
    if (!ImGui::BeginMenu("File")) return;
    if (ImGui::MenuItem("New")) requestNewDocument(s, ui.files);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) requestOpenFile(s, ui.files, "");
    if (ImGui::BeginMenu("Open recent", !s.config.recentFiles.empty())) {
        std::string chosen;
        for (const std::string& r : s.config.recentFiles)
            if (ImGui::MenuItem(r.c_str())) chosen = r;
        ImGui::Separator();
        if (ImGui::MenuItem("Clear list")) s.config.recentFiles.clear();
        ImGui::EndMenu();
        if (!chosen.empty()) requestOpenFile(s, ui.files, chosen);
    }
    drawOpenSceneItem(s, ui);
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) saveDocument(s, ui.files);
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) requestSaveAs(s, ui.files);
    ImGui::Separator();
    if (ImGui::MenuItem("Import...")) requestImport(s, ui.files, "");
    if (ImGui::MenuItem("Export...", "Ctrl+E", false, !s.document.keyframes.empty())) requestExport(s, ui.exportDialog);
    if (ImGui::MenuItem("Render...", "Ctrl+R", false, !s.document.keyframes.empty())) requestRender(s, ui.renderDialog);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(s, ui.files);
    ImGui::EndMenu();
}

// Edit > Set for selection: velocity, tangent length, fov and roll for all target keys; a field
// shows the common value, or "mixed" when the keys differ. Enter sets it (one undo step).
void setForSelectionMenu(EditorState& s) {
    static double values[4] = {0, 0, 0, 0};
    const KeyField fields[4] = {KeyField::Velocity, KeyField::TangentLength, KeyField::Fov, KeyField::Roll};
    ImGui::Text("%zu keys", selectionTargets(s).size());
    for (int i = 0; i < 4; ++i) {
        const std::optional<double> common = commonFieldValue(s, fields[i]);
        ImGui::PushID(i);
        ImGui::SetNextItemWidth(120.0f);
        if (!ImGui::IsItemActive() && common && !ImGui::IsAnyItemActive()) values[i] = *common;
        const bool entered = ImGui::InputDouble("##v", &values[i], 0.0, 0.0, common ? "%.4g" : "mixed",
                                                ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::SameLine();
        const bool set = ImGui::SmallButton("Set");
        ImGui::SameLine();
        ImGui::TextUnformatted(keyFieldName(fields[i]));
        if (entered || set) setFieldForSelection(s, fields[i], values[i]);
        ImGui::PopID();
    }
}

void editMenu(EditorState& s, EditorUi& ui) {
    if (!ImGui::BeginMenu("Edit")) return;
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, s.history.canUndo())) undoEdit(s);
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z / Ctrl+Y", false, s.history.canRedo())) redoEdit(s);
    ImGui::Separator();
    const bool has = !s.document.keyframes.empty();
    if (ImGui::MenuItem("Insert keyframe from view", "Ctrl+N")) insertKeyframeFromView(s);
    if (ImGui::MenuItem("Update keyframe from view", "Ctrl+U", false, has)) updateKeyframeFromView(s);
    if (ImGui::MenuItem("Insert keyframe on the path", "Insert", false, s.document.keyframes.size() >= 2))
        insertKeyframeOnPath(s);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("A key halfway (in time) along the segment after the current one, on the path");
    if (ImGui::MenuItem("Insert empty keyframe")) insertEmptyKeyframe(s);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The thesis' Insert: an all-zero key at the origin (flagged until set)");
    ImGui::Separator();
    const std::size_t targets = selectionTargets(s).size();
    if (ImGui::MenuItem("Select all", "Ctrl+A", false, has)) selectAllKeyframes(s);
    if (ImGui::MenuItem("Select none", "Esc / Alt+A", false, !s.selection.empty())) selectNoKeyframes(s);
    if (ImGui::MenuItem("Copy", "Ctrl+C", false, targets > 0)) copySelection(s, systemClipboard());
    if (ImGui::MenuItem("Cut", "Ctrl+X", false, targets > 0)) cutSelection(s, systemClipboard());
    if (ImGui::MenuItem("Paste", "Ctrl+V")) pasteKeyframes(s, systemClipboard());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Keys copied here or in another editor (scene file JSON), after the current key");
    if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, targets > 0)) duplicateSelection(s);
    if (ImGui::MenuItem(targets > 1 ? "Delete selected keyframes" : "Delete keyframe", "Delete", false, has)) deleteSelection(s);
    if (ImGui::MenuItem("Reverse order of the selection", nullptr, false, targets > 1)) reverseSelection(s);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("The selected keys swap places (first with last...); each keeps its look-at, velocity, fov and roll");
    if (ImGui::BeginMenu("Set for selection", targets > 0)) {
        setForSelectionMenu(s);
        ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Transform selection...", nullptr, false, has)) requestTransformDialog(s, ui.transformDialog);
    ImGui::Separator();
    if (ImGui::MenuItem("New orbit...")) openOrbitDialog(s, ui.orbitDialog);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Replace the keys by an orbit around a point, all looking at it");
    if (ImGui::MenuItem("Look at one point...", nullptr, false, has)) openLookAtDialog(s, ui.orbitDialog);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Set the look-at of every selected key to one point");
    ImGui::EndMenu();
}

void viewMenu(EditorState& s) {
    if (!ImGui::BeginMenu("View")) return;
    ImGui::MenuItem("Keyframes", "G", &s.view.keyframes);
    ImGui::MenuItem("Look-at lines", "L", &s.view.lookAtLines);
    ImGui::MenuItem("Path", "P", &s.view.path);
    ImGui::MenuItem("Tangent handles", "T", &s.view.tangentHandles);
    ImGui::MenuItem("Path camera", "C", &s.view.pathCamera);
    ImGui::MenuItem("Look through path camera", "V", &s.view.lookThroughPathCamera);
    ImGui::MenuItem("Overlays while looking through", "O", &s.view.overlaysInLookThrough);
    if (ImGui::BeginMenu("Gizmo")) {
        TransformTool& t = s.transform;
        ImGui::MenuItem("Show gizmo", nullptr, &t.visible);
        ImGui::Separator();
        if (ImGui::MenuItem("Move", "Alt+W / Alt+G", t.mode == GizmoMode::Translate)) t.mode = GizmoMode::Translate;
        if (ImGui::MenuItem("Rotate", "Alt+E / Alt+R", t.mode == GizmoMode::Rotate)) t.mode = GizmoMode::Rotate;
        if (ImGui::MenuItem("Scale", "Alt+S", t.mode == GizmoMode::Scale)) t.mode = GizmoMode::Scale;
        ImGui::Separator();
        if (ImGui::MenuItem("Pivot: selection centre", nullptr, t.pivot == TransformPivot::SelectionCentre))
            t.pivot = TransformPivot::SelectionCentre;
        if (ImGui::MenuItem("Pivot: current key", nullptr, t.pivot == TransformPivot::CurrentKey))
            t.pivot = TransformPivot::CurrentKey;
        if (ImGui::MenuItem("Pivot: a point picked in the scene...", nullptr, t.pivot == TransformPivot::Point))
            beginPointPick(s, PickTarget::GizmoPivot);
        ImGui::MenuItem("Keep look-at points", nullptr, &t.keepLookAt);
        ImGui::EndMenu();
    }
    ImGui::Separator();
    // A radio pair for 3D Gaussian Splatting scenes (kept in editor.ini); other scenes are points.
    if (ImGui::MenuItem("Splats as points", nullptr, s.config.splatsAsPoints)) s.config.splatsAsPoints = true;
    if (ImGui::MenuItem("Splats as splats", nullptr, !s.config.splatsAsPoints)) s.config.splatsAsPoints = false;
    ImGui::Separator();
    if (ImGui::MenuItem("Frame whole path", "F")) frameWholePath(s);
    if (ImGui::MenuItem("View from current keyframe", nullptr, false, !s.document.keyframes.empty()))
        viewFromCurrentKeyframe(s);
    ImGui::EndMenu();
}

// Show or hide each dockable panel; Reset layout docks them all as on the first start.
void windowMenu(EditorState& s, EditorUi& ui) {
    if (!ImGui::BeginMenu("Window")) return;
    PanelVisibility& p = s.config.panels;
    ImGui::MenuItem(kViewportWindow, nullptr, &p.viewport);
    ImGui::MenuItem(kSheetWindow, nullptr, &p.sheet);
    ImGui::MenuItem(kKeyframeListWindow, nullptr, &p.keyframes);
    ImGui::MenuItem(kVelocityWindow, nullptr, &p.velocity);
    ImGui::MenuItem(kPathSettingsWindow, nullptr, &p.settings);
    ImGui::MenuItem(kTimelineWindow, nullptr, &p.timeline);
    ImGui::Separator();
    if (ImGui::MenuItem("Reset layout")) {
        p = PanelVisibility{};
        ui.resetLayout = true;
    }
    ImGui::EndMenu();
}

void playbackMenu(EditorState& s) {
    if (!ImGui::BeginMenu("Playback")) return;
    if (ImGui::MenuItem(s.playback.playing ? "Pause" : "Play", "Space")) togglePlay(s.playback, s.path.duration());
    if (ImGui::MenuItem("Stop", "Backspace")) stopPlayback(s.playback);
    ImGui::MenuItem("Loop", nullptr, &s.playback.loop);
    ImGui::EndMenu();
}

}  // namespace

float drawMainMenu(EditorState& s, EditorUi& ui) {
    float height = 0.0f;
    if (ImGui::BeginMainMenuBar()) {
        fileMenu(s, ui);
        editMenu(s, ui);
        viewMenu(s);
        playbackMenu(s);
        drawSceneMenu(s, ui);
        windowMenu(s, ui);
        if (ImGui::BeginMenu("Help")) {
            if (ImGui::MenuItem("Shortcuts", "F1")) ui.showShortcuts = true;
            ImGui::EndMenu();
        }
        height = ImGui::GetWindowSize().y;
        ImGui::EndMainMenuBar();
    }
    drawSceneDialogs(s, ui);
    drawOrbitDialogs(s, ui.orbitDialog);
    return height;
}

}  // namespace app
