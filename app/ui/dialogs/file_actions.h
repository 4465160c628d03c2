#pragma once
#include <string>

#include "model/editor_state.h"
#include "model/loaded_document.h"
#include "ui/dialogs/file_browser.h"

namespace app {

// What to do once the user has answered the "unsaved changes" question.
enum class PendingAction { None, NewDocument, OpenFile, Quit };

// The file commands' browser, prompt and error modal.
struct FileUi {
    FileBrowser browser;
    // An action waiting for Save / Discard / Cancel, and the file it would open.
    PendingAction pending = PendingAction::None;
    std::string pendingPath;
    bool askUnsaved = false;  // open the prompt this frame
    // A failed load or save: the message shown in a modal (empty: none).
    std::string errorTitle;
    std::string errorMessage;
    bool showError = false;   // open the modal this frame
    // A save asked for while the path has errors (the CLI would refuse the file): the file it
    // would write, waiting for Save anyway / Cancel.
    std::string errorSavePath;
    bool askSaveWithErrors = false;  // open the prompt this frame
};

// File commands. Each that would drop unsaved changes first asks Save / Discard / Cancel.

// File > New: an empty untitled document.
void requestNewDocument(EditorState& state, FileUi& files);
// File > Open: `path` empty opens the file browser; otherwise opens that file (after the prompt).
void requestOpenFile(EditorState& state, FileUi& files, const std::string& path);
// Quit (Ctrl+Q, the window's close button): sets state.quit once the prompt allows it.
void requestQuit(EditorState& state, FileUi& files);
// File > Save: to the document's file, or Save As for an untitled document. True when written.
// While the path has errors (state.diagnostics, the CLI's check) it asks first: "Save anyway" /
// "Cancel" (false until answered).
bool saveDocument(EditorState& state, FileUi& files);
// Save to `path` now. Unless `overwriteChanges`, a file that another program changed since this
// editor opened or saved it is not written: the Overwrite / Save As / Reload prompt opens
// instead (false). True when written.
bool saveDocumentTo(EditorState& state, FileUi& files, const std::string& path, bool overwriteChanges);
// File > Save As: opens the file browser.
void requestSaveAs(const EditorState& state, FileUi& files);

// File > Import: `path` empty opens the file browser; otherwise imports that file now.
void requestImport(EditorState& state, FileUi& files, const std::string& path);
// Import `path` (campath::importPathFile) into a new untitled document, one undo step
// (importDocument); on failure the message is shown in a modal and the open document stays as it
// was. True when imported.
bool importFileNow(EditorState& state, FileUi& files, const std::string& path);

// Open `path` now (no prompt): on failure the core's message is shown in a modal and the open
// document stays as it was. True when opened.
bool openFileNow(EditorState& state, FileUi& files, const std::string& path);
// openFileNow of a file already read and baked (model/loaded_document.h's loadAndBake, e.g. on a
// worker thread at start-up): the same messages, checks and state afterwards, without baking again.
bool openLoadedFile(EditorState& state, FileUi& files, LoadedDocument read);
// Show `message` under `title` in the error modal (from the next frame on).
void showFileError(FileUi& files, const std::string& title, const std::string& message);

// Draw the file browser, the unsaved-changes prompt and the error modal; call once per frame.
void drawFileDialogs(EditorState& state, FileUi& files);

// "name.json *" style title: the file name (or "untitled") and a mark for unsaved changes.
std::string windowTitle(const EditorState& state);

}  // namespace app
