#pragma once
#include "model/editor_state.h"
#include "ui/panels/panel_layout.h"

namespace app {

// The toolbar: play/pause, stop, loop, time slider, rate, t / duration, look through the path
// camera, and capture buttons.
void drawToolbarPanel(EditorState& state, const PanelRect& rect);

}  // namespace app
