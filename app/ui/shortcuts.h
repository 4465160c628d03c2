#pragma once
#include "model/editor_state.h"

namespace app {

// Act on this frame's queued key presses (state.keyPresses) and clear the queue: Ctrl+N/U/S/O/Q/Z/Y,
// Space, F1, view toggles, keyframe navigation. Keys without Ctrl are ignored while a text field
// has focus; nothing but F1 acts while a modal is open.
void handleShortcuts(EditorState& state);
// The F1 window listing every shortcut (when state.showShortcuts).
void drawShortcutsWindow(EditorState& state);

}  // namespace app
