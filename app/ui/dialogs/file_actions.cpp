#include "ui/dialogs/file_actions.h"

#include <filesystem>

#include <imgui.h>

#include "campath/scene_file.h"
#include "campath/stale_temporaries.h"
#include "ui/dialogs/file_change_prompt.h"
#include "model/diagnostic_text.h"
#include "model/document_edits.h"

namespace app {
namespace {

const char* kUnsavedPopup = "Unsaved changes";
const char* kErrorPopup = "Problem##file-error";

void showError(EditorState& s, const std::string& title, const std::string& message) {
    s.files.errorTitle = title;
    s.files.errorMessage = message;
    s.files.showError = true;
}

std::string absolutePath(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(path, ec);
    return ec ? path : p.lexically_normal().string();
}

}  // namespace

bool saveDocumentTo(EditorState& s, const std::string& path, bool overwriteChanges) {
    if (s.editBefore) endWidgetEdit(s);
    // Another program saved the file since this editor read or wrote it: ask first.
    if (!overwriteChanges && checkBeforeSave(s.disk, absolutePath(path)) == SaveCheck::ChangedOnDisk) {
        s.disk.askSaveConflict = true;
        return false;
    }
    const campath::SaveResult r = campath::saveSceneFile(path, s.document);
    if (!r.ok) {
        showError(s, "Could not save", r.message);
        return false;
    }
    s.filePath = absolutePath(path);
    watchFile(s.disk, s.filePath);
    s.savedRevision = s.history.revision();
    s.statusMessage = "Saved " + s.filePath;
    if (!s.automated) {
        rememberRecentFile(s.config, s.filePath);
        saveConfig(s.config);
    }
    return true;
}

namespace {

bool saveTo(EditorState& s, const std::string& path) { return saveDocumentTo(s, path, false); }

// Run the action the prompt was guarding.
void runPending(EditorState& s) {
    const PendingAction action = s.files.pending;
    s.files.pending = PendingAction::None;
    switch (action) {
        case PendingAction::NewDocument:
            replaceDocument(s, campath::Document{}, "");
            s.statusMessage = "New document";
            break;
        case PendingAction::OpenFile:
            if (s.files.pendingPath.empty()) openFileBrowser(s.files.browser, FileBrowser::Purpose::Open, s.filePath);
            else openFileNow(s, s.files.pendingPath);
            break;
        case PendingAction::Quit:
            s.quit = true;
            break;
        case PendingAction::None:
            break;
    }
}

void request(EditorState& s, PendingAction action, const std::string& path) {
    s.files.pending = action;
    s.files.pendingPath = path;
    if (hasUnsavedChanges(s) && !s.automated) s.files.askUnsaved = true;
    else runPending(s);
}

}  // namespace

void requestNewDocument(EditorState& s) { request(s, PendingAction::NewDocument, ""); }
void requestOpenFile(EditorState& s, const std::string& path) { request(s, PendingAction::OpenFile, path); }
void requestQuit(EditorState& s) { request(s, PendingAction::Quit, ""); }

bool saveDocument(EditorState& s) {
    if (s.filePath.empty()) {
        requestSaveAs(s);
        return false;
    }
    return saveTo(s, s.filePath);
}

void requestSaveAs(EditorState& s) { openFileBrowser(s.files.browser, FileBrowser::Purpose::SaveAs, s.filePath); }

bool openFileNow(EditorState& s, const std::string& path) {
    const campath::LoadResult loaded = campath::loadSceneFile(path);
    if (const campath::Diagnostic* e = campath::firstError(loaded.diagnostics); e || !loaded.document) {
        showError(s, "Could not open " + path,
                  (e ? e->text() : std::string("unknown error")) + "\n\nThe open document was not changed.");
        return false;
    }
    replaceDocument(s, *loaded.document, absolutePath(path));
    // Temporaries of a save killed midway (".NAME.tmp-PID-XXXXXX" of a process that is gone).
    const std::filesystem::path opened(s.filePath);
    campath::removeStaleTemporaries(opened.parent_path().string(), opened.filename().string());
    std::size_t warnings = loaded.diagnostics.size();
    s.statusMessage = "Opened " + s.filePath;
    if (warnings)
        s.statusMessage += " (" + std::to_string(warnings) + " warning(s): " + diagnosticDisplayText(loaded.diagnostics[0]) + ")";
    if (!s.automated) {
        rememberRecentFile(s.config, s.filePath);
        saveConfig(s.config);
    }
    return true;
}

void drawFileDialogs(EditorState& s) {
    // Load and save errors. Drawn first: a popup opened in the frame another one closes would be
    // dropped by ImGui 1.86, so an error found below opens its modal next frame.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    if (s.files.showError) {
        ImGui::OpenPopup(kErrorPopup);
        s.files.showError = false;
    }
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(300, 0), ImVec2(display.x * 0.8f, display.y * 0.8f));
    if (ImGui::BeginPopupModal(kErrorPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted(s.files.errorTitle.c_str());
        ImGui::Separator();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
        ImGui::TextUnformatted(s.files.errorMessage.c_str());
        ImGui::PopTextWrapPos();
        ImGui::Spacing();
        if (ImGui::Button("OK", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    // Changed on disk (a save conflict, a reload offer): before the browser and the unsaved prompt,
    // so that a conflict found by their Save opens its modal next frame (see above).
    drawFileChangePrompts(s);

    // The file browser (Open or Save As).
    const FileBrowserResult browsed = drawFileBrowser(s.files.browser);
    if (const auto& chosen = browsed.chosen) {
        if (s.files.browser.purpose == FileBrowser::Purpose::Open) {
            openFileNow(s, *chosen);
        } else if (saveTo(s, *chosen)) {
            runPending(s);  // "Save" in the prompt of an untitled document, then go on (if any)
        } else {
            s.files.pending = PendingAction::None;  // the save failed: the guarded action is off
        }
    } else if (browsed.cancelled) {
        s.files.pending = PendingAction::None;  // Save As cancelled after "Save" in the prompt
    }

    // Save / Discard / Cancel.
    if (s.files.askUnsaved) {
        ImGui::OpenPopup(kUnsavedPopup);
        s.files.askUnsaved = false;
    }
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kUnsavedPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const std::string name = s.filePath.empty() ? "the untitled document" : std::filesystem::path(s.filePath).filename().string();
        ImGui::Text("Save the changes to %s?", name.c_str());
        ImGui::Spacing();
        if (ImGui::Button("Save", ImVec2(90, 0))) {
            ImGui::CloseCurrentPopup();
            if (s.filePath.empty()) requestSaveAs(s);  // runPending() follows the Save As
            else if (saveTo(s, s.filePath)) runPending(s);
            else s.files.pending = PendingAction::None;
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(90, 0))) {
            ImGui::CloseCurrentPopup();
            runPending(s);
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ImGui::CloseCurrentPopup();
            s.files.pending = PendingAction::None;
        }
        ImGui::EndPopup();
    }
}

std::string windowTitle(const EditorState& s) {
    const std::string name = s.filePath.empty() ? "untitled" : std::filesystem::path(s.filePath).filename().string();
    return name + (hasUnsavedChanges(s) ? " *" : "") + " - camera-editor";
}

}  // namespace app
