#pragma once
#include "model/editor_state.h"

namespace app {

// The keyframe list drawn into the current ImGui window at its available size: a table of every
// key (index, time at key, position, look-at, velocity, tangent length, fov, roll), the current
// one highlighted. A click makes a key current; a double-click on a value opens it for typing,
// applied on Enter or when the field loses focus (one undo step, model/keyframe_field.h), Escape
// cancels. Only the visible rows are built (ImGuiListClipper), so 100,000 keys scroll smoothly;
// when the current key changes elsewhere the list scrolls to it.
void drawKeyframeListContent(EditorState& state);

}  // namespace app
