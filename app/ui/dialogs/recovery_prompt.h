#pragma once
#include "model/editor_state.h"

namespace app {

// The modal offering a recovery copy left by a crashed editor: Restore (Enter, R), Discard (D),
// Later (Escape, L). Restore loads it as unsaved changes of its original file. Shown at start,
// one copy at a time; call once per frame.
void drawRecoveryPrompt(EditorState& state);

}  // namespace app
