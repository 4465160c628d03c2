#include "ui/dialogs/file_change_prompt.h"

#include <filesystem>

#include <imgui.h>

#include "ui/dialogs/file_actions.h"

namespace app {
namespace {

const char* kConflictPopup = "File changed on disk##save-conflict";
const char* kReloadPopup = "File changed on disk##reload";

std::string fileName(const EditorState& s) { return std::filesystem::path(s.disk.path).filename().string(); }

}  // namespace

void drawFileChangePrompts(EditorState& s, FileUi& f) {
    if (!s.automated) pollDiskWatch(s.disk, ImGui::GetTime());
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    // A save conflict outranks the reload offer (both ask about the same change).
    if (s.disk.askSaveConflict) {
        ImGui::OpenPopup(kConflictPopup);
        s.disk.askSaveConflict = false;
        s.disk.askReload = false;
    } else if (s.disk.askReload && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup(kReloadPopup);
        s.disk.askReload = false;
    }
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kConflictPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s was changed on disk by another program since you opened or saved it.", fileName(s).c_str());
        ImGui::TextUnformatted("Saving now would replace those changes.");
        ImGui::Spacing();
        if (ImGui::Button("Overwrite", ImVec2(100, 0))) {
            ImGui::CloseCurrentPopup();
            saveDocumentTo(s, f, s.filePath, true);
        }
        ImGui::SameLine();
        if (ImGui::Button("Save As...", ImVec2(100, 0))) {
            ImGui::CloseCurrentPopup();
            requestSaveAs(s, f);
        }
        ImGui::SameLine();
        if (ImGui::Button("Reload", ImVec2(100, 0))) {
            ImGui::CloseCurrentPopup();
            openFileNow(s, f, s.filePath);  // drops this editor's unsaved changes
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGuiKey_Escape))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kReloadPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s was changed on disk by another program.", fileName(s).c_str());
        ImGui::TextUnformatted(hasUnsavedChanges(s) ? "Reload it and lose your unsaved changes?" : "Reload it?");
        ImGui::Spacing();
        if (ImGui::Button("Reload", ImVec2(100, 0))) {
            ImGui::CloseCurrentPopup();
            openFileNow(s, f, s.filePath);
        }
        ImGui::SameLine();
        if (ImGui::Button("Keep mine", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGuiKey_Escape)) {
            ImGui::CloseCurrentPopup();
            declineReload(s.disk);
        }
        ImGui::EndPopup();
    }
}

}  // namespace app
