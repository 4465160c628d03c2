#pragma once
#include "model/editor_state.h"

namespace app {

// The toolbar: play/pause, stop, loop, time slider, rate, t / duration, look through the path
// camera, and capture buttons; drawn into the current window (the strip under the menu bar).
void drawToolbarContent(EditorState& state);

}  // namespace app
