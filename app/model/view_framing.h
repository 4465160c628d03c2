#pragma once
#include "model/editor_state.h"

namespace app {

// Move the free camera so it sees every keyframe (and look-at point), from above and behind the
// path's centre; the test scene when there are no keys.
void frameWholePath(EditorState& state);
// Put the free camera at the current keyframe, looking along its view direction (nothing when
// the list is empty).
void viewFromCurrentKeyframe(EditorState& state);

// Turn the free camera by `degrees` about the vertical axis through the centre of the keyframes
// (the benchmark's moving view).
void orbitAroundPath(EditorState& state, double degrees);

}  // namespace app
