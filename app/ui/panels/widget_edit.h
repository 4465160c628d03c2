#pragma once
#include <functional>

#include "model/editor_state.h"

namespace app {

// Call right after an ImGui widget that edits the document. `changed` is the widget's return
// value and `apply` writes its new value into the document (through setKeyframe or the like).
// A widget edit begins when the widget activates and ends when it deactivates, so one drag or one
// typed value is one undo step; a change without an active widget is a step of its own.
void applyWidgetEdit(EditorState& state, bool changed, const std::function<void()>& apply);

}  // namespace app
