#include "ui/dialogs/recovery_prompt.h"

#include <filesystem>
#include <string>

#include <imgui.h>

#include "model/count_text.h"

#include "model/autosave.h"
#include "model/view_framing.h"

namespace app {
namespace {

const char* kPopup = "Recover unsaved changes##recovery";

bool pressed(ImGuiKey key) { return ImGui::IsKeyPressed(key, false); }

}  // namespace

void drawRecoveryPrompt(EditorState& s, Autosave& a, FileUi& files) {
    // Wait while another modal (an error) is up: opening ours in its frame would drop one of them.
    if (a.askRestore && !a.pending.empty() && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup(kPopup);
        a.askRestore = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    // Always: it opens in the first frames, before the window has its final size.
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    if (a.pending.empty()) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    const RecoveryEntry& entry = a.pending.front();
    const std::string name = entry.originalPath.empty() ? std::string("an untitled document")
                                                         : std::filesystem::path(entry.originalPath).filename().string();
    ImGui::Text("camera-editor did not exit cleanly last time.");
    ImGui::Text("A recovery copy of %s from %s was found.", name.c_str(), entry.savedAt.c_str());
    if (!entry.originalPath.empty()) ImGui::TextDisabled("%s", entry.originalPath.c_str());
    if (a.pending.size() > 1)
        ImGui::TextDisabled("(%s more after this one)", countText(a.pending.size() - 1, "recovery copy", "recovery copies").c_str());
    ImGui::Spacing();
    ImGui::TextWrapped("Restore opens it as unsaved changes of that file; save to keep them.");
    ImGui::Spacing();

    enum class Answer { None, Restore, Discard, Later } answer = Answer::None;
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    if (ImGui::Button("Restore", ImVec2(100, 0)) || pressed(ImGuiKey_Enter) || pressed(ImGuiKey_KeypadEnter) ||
        pressed(ImGuiKey_R))
        answer = Answer::Restore;
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(100, 0)) || pressed(ImGuiKey_D)) answer = Answer::Discard;
    ImGui::SameLine();
    if (ImGui::Button("Later", ImVec2(100, 0)) || pressed(ImGuiKey_Escape) || pressed(ImGuiKey_L)) answer = Answer::Later;
    ImGui::TextDisabled("Enter: Restore   D: Discard   Esc: Later (ask again at the next start)");

    if (answer != Answer::None) {
        ImGui::CloseCurrentPopup();
        if (answer == Answer::Restore) {
            std::string error;
            if (restorePendingRecovery(a, s, error))
                viewFromCurrentKeyframe(s);
            else
                showFileError(files, "Could not restore the recovery copy",
                              error + "\n\nThe copy was kept; the open document was not changed.");
        } else if (answer == Answer::Discard) {
            discardPendingRecovery(a);
        } else {
            postponePendingRecovery(a);
        }
        a.askRestore = !a.pending.empty();  // the next copy, once this modal has closed
    }
    ImGui::EndPopup();
}

}  // namespace app
