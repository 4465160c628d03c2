#pragma once
#include "model/editor_state.h"
#include "ui/panels/panel_layout.h"

namespace app {

// The thesis' keyframe window: "Keyframe k of n", the current key's fields (drag or type),
// navigation, insert empty / delete, the segments before and after, and the path settings.
void drawKeyframeSheetPanel(EditorState& state, const PanelRect& rect);

}  // namespace app
