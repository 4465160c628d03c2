#pragma once
#include <string>

#include "model/editor_state.h"

namespace app {

// File commands. Each that would drop unsaved changes first asks Save / Discard / Cancel.

// File > New: an empty untitled document.
void requestNewDocument(EditorState& state);
// File > Open: `path` empty opens the file browser; otherwise opens that file (after the prompt).
void requestOpenFile(EditorState& state, const std::string& path);
// Quit (Ctrl+Q, the window's close button): sets state.quit once the prompt allows it.
void requestQuit(EditorState& state);
// File > Save: to the document's file, or Save As for an untitled document. True when written.
bool saveDocument(EditorState& state);
// Save to `path` now. Unless `overwriteChanges`, a file that another program changed since this
// editor opened or saved it is not written: the Overwrite / Save As / Reload prompt opens
// instead (false). True when written.
bool saveDocumentTo(EditorState& state, const std::string& path, bool overwriteChanges);
// File > Save As: opens the file browser.
void requestSaveAs(EditorState& state);

// Open `path` now (no prompt): on failure the core's message is shown in a modal and the open
// document stays as it was. True when opened.
bool openFileNow(EditorState& state, const std::string& path);

// Draw the file browser, the unsaved-changes prompt and the error modal; call once per frame.
void drawFileDialogs(EditorState& state);

// "name.json *" style title: the file name (or "untitled") and a mark for unsaved changes.
std::string windowTitle(const EditorState& state);

}  // namespace app
