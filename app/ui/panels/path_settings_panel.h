#pragma once
#include "model/editor_state.h"

namespace app {

// The document's path settings (ease fraction, speed profile, tangent mode, view interpolation,
// arc length, tension, closed loop, total duration), drawn into the current window. Each change
// is one document edit (undo, re-bake).
void drawPathSettingsContent(EditorState& state);

}  // namespace app
