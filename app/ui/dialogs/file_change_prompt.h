#pragma once
#include "model/editor_state.h"
#include "ui/dialogs/file_actions.h"

namespace app {

// The prompts about the open file changing on disk (the logic is model/disk_watch.h): polls the
// file once a second; "changed on disk, reload?" (Reload / Keep mine) when another program saved
// it, and "changed since you opened it" (Overwrite / Save As / Reload / Cancel) when a save found
// it changed. Called by drawFileDialogs once per frame.
void drawFileChangePrompts(EditorState& state, FileUi& files);

}  // namespace app
