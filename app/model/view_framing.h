#pragma once
#include "model/editor_state.h"

namespace app {

// Move the free camera so it sees every keyframe (and look-at point) and the user's scene when one
// is shown, from above and behind their centre (the test scene's area when there is neither); the
// fly speed follows the framed size.
void frameWholePath(EditorState& state);
// Put the free camera at the current keyframe, looking along its view direction (nothing when
// the list is empty).
void viewFromCurrentKeyframe(EditorState& state);

// Turn the free camera by `degrees` about the vertical axis through the centre of the keyframes
// (the benchmark's moving view).
void orbitAroundPath(EditorState& state, double degrees);

}  // namespace app
