#pragma once
#include "model/editor_state.h"

namespace app {

// The "Keyframes" window's content: a table of all keys, the current one highlighted, a click
// selects; drawn into the current window. (A minimal table here; the velocity-curves work
// replaces keyframe_list_panel.cpp with the full, editable list.)
void drawKeyframeListContent(EditorState& state);

}  // namespace app
