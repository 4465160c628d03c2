#include "ui/shortcuts.h"

#include <cstdio>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // GetTopMostPopupModal, ClosePopupsExceptModals: menus vs. modals

#include "model/document_edits.h"
#include "model/selection_edits.h"
#include "ui/system_clipboard.h"
#include "model/view_framing.h"

namespace app {
namespace {

struct ShortcutLine {
    const char* keys;
    const char* action;
};

constexpr ShortcutLine kShortcuts[] = {
    {"Right mouse drag", "look around"},
    {"W A S D", "fly forward / left / back / right"},
    {"Q / E", "fly down / up"},
    {"Shift", "fly 4x faster"},
    {"Mouse wheel", "dolly towards the point under the cursor"},
    {"Shift+wheel", "change the fly speed (also in the toolbar)"},
    {"Middle drag, Alt+left drag", "orbit around the point under the cursor (else the current key's look-at)"},
    {"Left click on a glyph", "make that keyframe current"},
    {"Drag a green handle", "change the current key's tangent length"},
    {"Ctrl+N", "insert a keyframe from the view after the current one"},
    {"Ctrl+U", "update the current keyframe from the view"},
    {"Insert", "insert a keyframe on the path, halfway (in time) to the next key"},
    {"Delete", "delete the selected keyframes (the current one when none is selected)"},
    {"Click / Shift+click / Ctrl+click", "select a key / extend to it / toggle it (viewport, list, timeline, curve)"},
    {"Left drag on empty space", "box select in the viewport and the timeline (Shift adds)"},
    {"Ctrl+A, Esc / Alt+A", "select all keys, select none"},
    {"Ctrl+C / Ctrl+X / Ctrl+V", "copy / cut / paste the selected keys (scene file JSON on the clipboard)"},
    {"Ctrl+D", "duplicate the selected keys (after the last of them)"},
    {"Home / Page Up / Page Down / End", "first / previous / next / last keyframe"},
    {"Space", "play / pause"},
    {"Backspace", "stop (back to t = 0)"},
    {"V", "look through the path camera (overlays hidden)"},
    {"O", "show the overlays while looking through"},
    {"G / L / P / T / C", "show keyframes / look-at lines / path / tangent handles / path camera"},
    {"F", "frame the whole path"},
    {"Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y", "undo, redo, redo"},
    {"Ctrl+O / Ctrl+S / Ctrl+Shift+S", "open / save / save as"},
    {"Ctrl+E", "export (glTF, nerfstudio, CSV)"},
    {"Ctrl+R", "render the flythrough (PNG frames or a video)"},
    {"Alt+W / Alt+E / Alt+R", "gizmo: move / rotate / scale (Blender: Alt+G / Alt+R / Alt+S); Ctrl while dragging snaps"},
    {"Ctrl+Q", "quit"},
    {"F1", "this window (Esc closes it, and open menus)"},
    {"", "letter keys act when the mouse is over the 3D view or it has focus"},
};

void handleCtrl(EditorState& s, EditorUi& ui, const KeyPress& k, bool typing) {
    const bool shift = (k.mods & GLFW_MOD_SHIFT) != 0;
    switch (k.key) {
        case GLFW_KEY_N: insertKeyframeFromView(s); break;
        case GLFW_KEY_U: updateKeyframeFromView(s); break;
        case GLFW_KEY_S:
            if (shift) requestSaveAs(s, ui.files);
            else saveDocument(s, ui.files);
            break;
        case GLFW_KEY_O: requestOpenFile(s, ui.files, ""); break;
        case GLFW_KEY_E:
            if (!s.document.keyframes.empty()) requestExport(s, ui.exportDialog);
            break;
        case GLFW_KEY_R:
            if (!s.document.keyframes.empty()) requestRender(s, ui.renderDialog);
            break;
        case GLFW_KEY_Q: requestQuit(s, ui.files); break;
        case GLFW_KEY_Z:
            if (typing) break;  // the text field has its own undo
            if (shift) redoEdit(s);
            else undoEdit(s);
            break;
        case GLFW_KEY_Y:
            if (!typing) redoEdit(s);
            break;
        case GLFW_KEY_A:
            if (!typing) selectAllKeyframes(s);
            break;
        case GLFW_KEY_C:
            if (!typing) copySelection(s, systemClipboard());
            break;
        case GLFW_KEY_X:
            if (!typing) cutSelection(s, systemClipboard());
            break;
        case GLFW_KEY_V:
            if (!typing) pasteKeyframes(s, systemClipboard());
            break;
        case GLFW_KEY_D:
            if (!typing) duplicateSelection(s);
            break;
        default: break;
    }
}

// Flip a view toggle and say so in the status bar.
void toggle(EditorState& s, bool& flag, const char* what) {
    flag = !flag;
    s.statusMessage = std::string(what) + (flag ? " shown" : " hidden");
}

// A letter key: acts on the 3D view, so only when the viewport has the mouse or the focus.
void handleLetter(EditorState& s, const KeyPress& k) {
    switch (k.key) {
        case GLFW_KEY_V:
            s.view.lookThroughPathCamera = !s.view.lookThroughPathCamera;
            s.statusMessage = s.view.lookThroughPathCamera
                                  ? "looking through the path camera (V flies again, O shows the overlays)"
                                  : "flying the free camera";
            break;
        case GLFW_KEY_O: toggle(s, s.view.overlaysInLookThrough, "overlays while looking through:"); break;
        case GLFW_KEY_G: toggle(s, s.view.keyframes, "keyframes"); break;
        case GLFW_KEY_L: toggle(s, s.view.lookAtLines, "look-at lines"); break;
        case GLFW_KEY_P: toggle(s, s.view.path, "path"); break;
        case GLFW_KEY_T: toggle(s, s.view.tangentHandles, "tangent handles"); break;
        case GLFW_KEY_C: toggle(s, s.view.pathCamera, "path camera"); break;
        case GLFW_KEY_F: {
            frameWholePath(s);
            char text[96];
            std::snprintf(text, sizeof text, "framed the whole path (fly speed %.1f units/s kept)", s.camera.speed);
            s.statusMessage = text;
            break;
        }
        default: break;
    }
}

bool isLetter(int key) { return key >= GLFW_KEY_A && key <= GLFW_KEY_Z; }

void handlePlain(EditorState& s, const KeyPress& k) {
    switch (k.key) {
        case GLFW_KEY_SPACE: togglePlay(s.playback, s.path.duration()); break;
        case GLFW_KEY_BACKSPACE: stopPlayback(s.playback); break;
        case GLFW_KEY_HOME: stepSelection(s, KeyStep::First); break;
        case GLFW_KEY_END: stepSelection(s, KeyStep::Last); break;
        case GLFW_KEY_PAGE_UP: stepSelection(s, KeyStep::Previous); break;
        case GLFW_KEY_PAGE_DOWN: stepSelection(s, KeyStep::Next); break;
        case GLFW_KEY_INSERT: insertKeyframeOnPath(s); break;
        case GLFW_KEY_DELETE: deleteSelection(s); break;
        default: break;
    }
}

}  // namespace

void handleShortcuts(EditorState& s, EditorUi& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool typing = io.WantTextInput;
    // A modal (a prompt, a dialog, the render progress) has the keyboard; a menu or a combo's
    // list (a non-modal popup) does not keep the global shortcuts from acting.
    const bool modal = ImGui::GetTopMostPopupModal() != nullptr;
    bool menuOpen = !modal && ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    for (const KeyPress& k : s.keyPresses) {
        if (k.key == GLFW_KEY_F1) {
            ui.showShortcuts = !ui.showShortcuts;
            continue;
        }
        if (modal) continue;
        if (k.key == GLFW_KEY_ESCAPE) {  // closes the open menu, else the F1 window
            if (menuOpen) {
                ImGui::ClosePopupsExceptModals();
                menuOpen = false;
            } else if (ui.showShortcuts) {
                ui.showShortcuts = false;
            } else if (!typing && s.pick.waiting == PickTarget::None) {  // a pick takes Esc to cancel
                selectNoKeyframes(s);
            }
            continue;
        }
        if (k.mods & GLFW_MOD_CONTROL) {
            if (menuOpen) {  // the shortcut wins over the menu, which closes
                ImGui::ClosePopupsExceptModals();
                menuOpen = false;
            }
            handleCtrl(s, ui, k, typing);
            continue;
        }
        if (!typing && !menuOpen && k.key == GLFW_KEY_A && (k.mods & GLFW_MOD_ALT)) {
            selectNoKeyframes(s);
            continue;
        }
        if (typing || menuOpen || (k.mods & (GLFW_MOD_ALT | GLFW_MOD_SUPER))) continue;
        if (isLetter(k.key)) {
            if (s.viewport.hasKeyboard) handleLetter(s, k);
        } else {
            handlePlain(s, k);
        }
    }
    s.keyPresses.clear();
}

void drawShortcutsWindow(EditorUi& ui) {
    if (!ui.showShortcuts) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyleColorVec4(ImGuiCol_PopupBg));
    const bool open = ImGui::Begin("Shortcuts (F1)", &ui.showShortcuts,
                                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_NoCollapse);
    ImGui::PopStyleColor();
    if (open) {
        if (ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (const ShortcutLine& line : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                if (line.keys[0] == '\0') ImGui::TextDisabled("note");
                else ImGui::TextUnformatted(line.keys);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(line.action);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace app
