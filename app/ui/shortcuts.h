#pragma once
#include "model/editor_state.h"
#include "ui/editor_ui.h"

namespace app {

// Act on this frame's queued key presses (state.keyPresses) and clear the queue: Ctrl+N/U/S/O/Q/Z/Y,
// Space, F1, view toggles, keyframe navigation. Ctrl shortcuts act whatever is open but a modal
// (an open menu closes first); Esc closes an open menu, else the F1 window. Keys without Ctrl are
// ignored while a text field or a menu has the keyboard, and letters (view toggles) act only
// when the viewport has the mouse or the focus (state.viewport.hasKeyboard); nothing but F1 acts
// while a modal is open.
void handleShortcuts(EditorState& state, EditorUi& ui);
// The F1 window listing every shortcut (when ui.showShortcuts).
void drawShortcutsWindow(EditorUi& ui);

}  // namespace app
