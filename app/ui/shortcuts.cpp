#include "ui/shortcuts.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "model/document_edits.h"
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
    {"Mouse wheel", "change the fly speed"},
    {"Middle drag, Alt+left drag", "orbit around the point under the cursor"},
    {"Left click on a glyph", "make that keyframe current"},
    {"Drag a green handle", "change the current key's tangent length"},
    {"Ctrl+N", "insert a keyframe from the view after the current one"},
    {"Ctrl+U", "update the current keyframe from the view"},
    {"Insert / Delete", "insert an empty keyframe / delete the current one"},
    {"Home / Page Up / Page Down / End", "first / previous / next / last keyframe"},
    {"Space", "play / pause"},
    {"Backspace", "stop (back to t = 0)"},
    {"V", "look through the path camera"},
    {"G / L / P / T / C", "show keyframes / look-at lines / path / tangent handles / path camera"},
    {"F", "frame the whole path"},
    {"Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y", "undo, redo, redo"},
    {"Ctrl+O / Ctrl+S / Ctrl+Shift+S", "open / save / save as"},
    {"Ctrl+E", "export (glTF, nerfstudio, CSV)"},
    {"Ctrl+R", "render the flythrough (PNG frames or a video)"},
    {"Ctrl+Q", "quit"},
    {"F1", "this window"},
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
        default: break;
    }
}

void handlePlain(EditorState& s, const KeyPress& k) {
    switch (k.key) {
        case GLFW_KEY_SPACE: togglePlay(s.playback, s.path.duration()); break;
        case GLFW_KEY_BACKSPACE: stopPlayback(s.playback); break;
        case GLFW_KEY_V: s.view.lookThroughPathCamera = !s.view.lookThroughPathCamera; break;
        case GLFW_KEY_G: s.view.keyframes = !s.view.keyframes; break;
        case GLFW_KEY_L: s.view.lookAtLines = !s.view.lookAtLines; break;
        case GLFW_KEY_P: s.view.path = !s.view.path; break;
        case GLFW_KEY_T: s.view.tangentHandles = !s.view.tangentHandles; break;
        case GLFW_KEY_C: s.view.pathCamera = !s.view.pathCamera; break;
        case GLFW_KEY_F: frameWholePath(s); break;
        case GLFW_KEY_HOME: stepSelection(s, KeyStep::First); break;
        case GLFW_KEY_END: stepSelection(s, KeyStep::Last); break;
        case GLFW_KEY_PAGE_UP: stepSelection(s, KeyStep::Previous); break;
        case GLFW_KEY_PAGE_DOWN: stepSelection(s, KeyStep::Next); break;
        case GLFW_KEY_INSERT: insertEmptyKeyframe(s); break;
        case GLFW_KEY_DELETE: deleteCurrentKeyframe(s); break;
        default: break;
    }
}

}  // namespace

void handleShortcuts(EditorState& s, EditorUi& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool typing = io.WantTextInput;
    const bool modal = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    for (const KeyPress& k : s.keyPresses) {
        if (k.key == GLFW_KEY_F1) {
            ui.showShortcuts = !ui.showShortcuts;
            continue;
        }
        if (modal) continue;
        if (k.mods & GLFW_MOD_CONTROL) handleCtrl(s, ui, k, typing);
        else if (!typing && !(k.mods & GLFW_MOD_ALT)) handlePlain(s, k);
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
                ImGui::TextUnformatted(line.keys);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(line.action);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace app
