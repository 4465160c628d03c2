#include "ui/dialogs/file_actions.h"

#include <filesystem>

#include <imgui.h>

#include "campath/export/path_import.h"
#include "campath/scene_file.h"
#include "campath/stale_temporaries.h"
#include "ui/dialogs/file_change_prompt.h"
#include "model/count_text.h"
#include "model/diagnostic_text.h"
#include "model/document_edits.h"

namespace app {
namespace {

const char* kUnsavedPopup = "Unsaved changes";
const char* kErrorPopup = "Problem##file-error";
const char* kSaveErrorsPopup = "Save with errors?";

void drawSaveWithErrorsPrompt(EditorState& s, FileUi& f);

std::string absolutePath(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(path, ec);
    return ec ? path : p.lexically_normal().string();
}

}  // namespace

bool saveDocumentTo(EditorState& s, FileUi& f, const std::string& path, bool overwriteChanges) {
    if (s.editBefore) endWidgetEdit(s);
    // Another program saved the file since this editor read or wrote it: ask first.
    if (!overwriteChanges && checkBeforeSave(s.disk, absolutePath(path)) == SaveCheck::ChangedOnDisk) {
        s.disk.askSaveConflict = true;
        return false;
    }
    const campath::SaveResult r = campath::saveSceneFile(path, s.document);
    if (!r.ok) {
        showFileError(f, "Could not save", r.message);
        return false;
    }
    markSaved(s, absolutePath(path));
    watchFile(s.disk, s.filePath);
    s.statusMessage = "Saved " + s.filePath;
    if (!s.automated) {
        rememberRecentFile(s.config, s.filePath);
        saveConfig(s.config);
    }
    return true;
}

namespace {

// Save to `path`, unless the path has errors: then ask Save anyway / Cancel first (false).
bool saveTo(EditorState& s, FileUi& f, const std::string& path) {
    refreshStaleDiagnostics(s);
    if (campath::hasErrors(s.diagnostics) && !s.automated) {
        f.errorSavePath = path;
        f.askSaveWithErrors = true;
        return false;
    }
    return saveDocumentTo(s, f, path, false);
}

// Run the action the prompt was guarding.
void runPending(EditorState& s, FileUi& f) {
    const PendingAction action = f.pending;
    f.pending = PendingAction::None;
    switch (action) {
        case PendingAction::NewDocument:
            replaceDocument(s, campath::Document{}, "");
            s.statusMessage = "New document";
            break;
        case PendingAction::OpenFile:
            if (f.pendingPath.empty()) openFileBrowser(f.browser, FileBrowser::Purpose::Open, s.filePath);
            else openFileNow(s, f, f.pendingPath);
            break;
        case PendingAction::Quit:
            s.quit = true;
            break;
        case PendingAction::None:
            break;
    }
}

void request(EditorState& s, FileUi& f, PendingAction action, const std::string& path) {
    f.pending = action;
    f.pendingPath = path;
    if (hasUnsavedChanges(s) && !s.automated) f.askUnsaved = true;
    else runPending(s, f);
}

}  // namespace

void requestNewDocument(EditorState& s, FileUi& f) { request(s, f, PendingAction::NewDocument, ""); }
void requestOpenFile(EditorState& s, FileUi& f, const std::string& path) { request(s, f, PendingAction::OpenFile, path); }
void requestQuit(EditorState& s, FileUi& f) { request(s, f, PendingAction::Quit, ""); }

bool saveDocument(EditorState& s, FileUi& f) {
    if (s.filePath.empty()) {
        requestSaveAs(s, f);
        return false;
    }
    return saveTo(s, f, s.filePath);
}

void requestSaveAs(const EditorState& s, FileUi& f) { openFileBrowser(f.browser, FileBrowser::Purpose::SaveAs, s.filePath); }

bool openFileNow(EditorState& s, FileUi& f, const std::string& path) { return openLoadedFile(s, f, loadAndBake(path)); }

bool openLoadedFile(EditorState& s, FileUi& f, LoadedDocument read) {
    const std::string& path = read.file;
    campath::LoadResult& loaded = read.loaded;
    if (const campath::Diagnostic* e = campath::firstError(loaded.diagnostics); e || !loaded.document) {
        showFileError(f, "Could not open " + path,
                  (e ? e->text() : std::string("unknown error")) + "\n\nThe open document was not changed.");
        return false;
    }
    // Moved, not copied, with the path loadAndBake baked: the keys are held once, baked once.
    replaceDocument(s, std::move(*loaded.document), std::move(read.path), absolutePath(path));
    // Temporaries of a save killed midway (".NAME.tmp-PID-XXXXXX" of a process that is gone).
    const std::filesystem::path opened(s.filePath);
    campath::removeStaleTemporaries(opened.parent_path().string(), opened.filename().string());
    std::size_t warnings = loaded.diagnostics.size();
    s.statusMessage = "Opened " + s.filePath;
    if (warnings)
        s.statusMessage += " (" + countText(warnings, "warning") + ": " +
                           diagnosticDisplayText(loaded.diagnostics[0], s.document.keyframes.size()) + ")";
    if (!s.automated) {
        rememberRecentFile(s.config, s.filePath);
        saveConfig(s.config);
    }
    return true;
}

void requestImport(EditorState& s, FileUi& f, const std::string& path) {
    if (path.empty()) openFileBrowser(f.browser, FileBrowser::Purpose::Import, s.filePath);
    else importFileNow(s, f, path);
}

bool importFileNow(EditorState& s, FileUi& f, const std::string& path) {
    const campath::ImportResult r = campath::importPathFile(path, campath::ImportOptions{});
    if (const campath::Diagnostic* e = campath::firstError(r.diagnostics); e || !r.document) {
        showFileError(f, "Could not import " + path,
                      (e ? e->text() : std::string("unknown error")) + "\n\nThe open document was not changed.");
        return false;
    }
    const std::size_t keys = r.document->keyframes.size();
    importDocument(s, *r.document);
    s.statusMessage = "Imported " + std::to_string(keys) + " keyframes from " + path;
    if (r.fit) s.statusMessage += " (fitted to " + std::to_string(r.fit->samples) + " poses)";
    s.statusMessage += "; Ctrl+Z undoes";
    return true;
}

void showFileError(FileUi& f, const std::string& title, const std::string& message) {
    f.errorTitle = title;
    f.errorMessage = message;
    f.showError = true;
}

void drawFileDialogs(EditorState& s, FileUi& f) {
    // Load and save errors. Drawn first: a popup opened in the frame another one closes would be
    // dropped by ImGui 1.86, so an error found below opens its modal next frame.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    if (f.showError) {
        ImGui::OpenPopup(kErrorPopup);
        f.showError = false;
    }
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(300, 0), ImVec2(display.x * 0.8f, display.y * 0.8f));
    if (ImGui::BeginPopupModal(kErrorPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted(f.errorTitle.c_str());
        ImGui::Separator();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
        ImGui::TextUnformatted(f.errorMessage.c_str());
        ImGui::PopTextWrapPos();
        ImGui::Spacing();
        if (ImGui::Button("OK", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGuiKey_Enter) ||
            ImGui::IsKeyPressed(ImGuiKey_Escape))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    // Changed on disk (a save conflict, a reload offer): before the browser and the unsaved prompt,
    // so that a conflict found by their Save opens its modal next frame (see above).
    drawFileChangePrompts(s, f);

    // The file browser (Open or Save As).
    const FileBrowserResult browsed = drawFileBrowser(f.browser);
    if (const auto& chosen = browsed.chosen) {
        if (f.browser.purpose == FileBrowser::Purpose::Open) {
            openFileNow(s, f, *chosen);
        } else if (f.browser.purpose == FileBrowser::Purpose::Import) {
            importFileNow(s, f, *chosen);
        } else if (saveTo(s, f, *chosen)) {
            runPending(s, f);  // "Save" in the prompt of an untitled document, then go on (if any)
        } else if (!f.askSaveWithErrors) {
            f.pending = PendingAction::None;  // the save failed: the guarded action is off
        }
    } else if (browsed.cancelled) {
        f.pending = PendingAction::None;  // Save As cancelled after "Save" in the prompt
    }

    // Save anyway / Cancel for a path with errors (after the prompt and browser that ask for it:
    // their popup closes this frame, so this one opens next frame).
    drawSaveWithErrorsPrompt(s, f);

    // Save / Discard / Cancel.
    if (f.askUnsaved) {
        ImGui::OpenPopup(kUnsavedPopup);
        f.askUnsaved = false;
    }
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kUnsavedPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const std::string name = s.filePath.empty() ? "the untitled document" : std::filesystem::path(s.filePath).filename().string();
        ImGui::Text("Save the changes to %s?", name.c_str());
        ImGui::Spacing();
        if (ImGui::Button("Save", ImVec2(90, 0))) {
            ImGui::CloseCurrentPopup();
            if (s.filePath.empty()) requestSaveAs(s, f);  // runPending() follows the Save As
            else if (saveTo(s, f, s.filePath)) runPending(s, f);
            else if (!f.askSaveWithErrors) f.pending = PendingAction::None;
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(90, 0))) {
            ImGui::CloseCurrentPopup();
            runPending(s, f);
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGuiKey_Escape)) {
            ImGui::CloseCurrentPopup();
            f.pending = PendingAction::None;
        }
        ImGui::EndPopup();
    }
}

namespace {

void drawSaveWithErrorsPrompt(EditorState& s, FileUi& f) {
    if (f.askSaveWithErrors) {
        ImGui::OpenPopup(kSaveErrorsPopup);
        f.askSaveWithErrors = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kSaveErrorsPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    std::size_t errors = 0;
    for (const campath::Diagnostic& d : s.diagnostics) errors += d.severity == campath::Diagnostic::Severity::Error;
    const campath::Diagnostic* first = campath::firstError(s.diagnostics);
    ImGui::Text("The path has %s; camera-editor info, sample, export and render refuse this file:",
                countText(errors, "error").c_str());
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    if (first) ImGui::TextUnformatted(diagnosticDisplayText(*first, s.document.keyframes.size()).c_str());
    ImGui::PopTextWrapPos();
    ImGui::Spacing();
    if (ImGui::Button("Save anyway", ImVec2(110, 0))) {
        ImGui::CloseCurrentPopup();
        if (saveDocumentTo(s, f, f.errorSavePath, false)) {
            s.statusMessage += " (with " + countText(errors, "error") + ")";
            runPending(s, f);
        } else {
            f.pending = PendingAction::None;
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGuiKey_Escape)) {
        ImGui::CloseCurrentPopup();
        f.pending = PendingAction::None;
        s.statusMessage = "not saved: the path has " + countText(errors, "error");
    }
    ImGui::EndPopup();
}

}  // namespace

std::string windowTitle(const EditorState& s) {
    const std::string name = s.filePath.empty() ? "untitled" : std::filesystem::path(s.filePath).filename().string();
    return name + (hasUnsavedChanges(s) ? " *" : "") + " - camera-editor";
}

}  // namespace app
