#pragma once
#include "model/editor_state.h"

namespace app {

// The thesis' keyframe window: "Keyframe k of n", the current key's fields (drag or type),
// navigation, insert empty / delete, and the segments before and after; drawn into the current
// window. (The path settings are a window of their own: path_settings_panel.h.)
void drawKeyframeSheetContent(EditorState& state);

}  // namespace app
