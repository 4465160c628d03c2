#pragma once
#include "model/autosave.h"
#include "model/editor_state.h"
#include "ui/dialogs/file_actions.h"

namespace app {

// The modal offering a recovery copy left by a crashed editor: Restore (Enter, R), Discard (D),
// Later (Escape, L). Restore loads it as unsaved changes of its original file. Shown at start,
// one copy at a time; call once per frame. A copy that cannot be loaded is reported in the file
// error modal of `files`.
void drawRecoveryPrompt(EditorState& state, Autosave& autosave, FileUi& files);

}  // namespace app
