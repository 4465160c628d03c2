#pragma once
#include "model/editor_state.h"

namespace app {

// The status bar: the core's diagnostics of the path (first error or warning, with a count and a
// tooltip listing all), else the last action's message; key count and duration at the right.
// Drawn into the current window (the strip at the bottom).
void drawStatusBarContent(EditorState& state);

}  // namespace app
