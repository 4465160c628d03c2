#pragma once
#include "model/editor_state.h"
#include "ui/panels/panel_layout.h"

namespace app {

// The status bar: the core's diagnostics of the path (first error or warning, with a count and a
// tooltip listing all), else the last action's message; key count and duration at the right.
void drawStatusBar(EditorState& state, const PanelRect& rect);

}  // namespace app
