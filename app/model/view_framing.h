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

// The mean position of the document's keys (the origin when there are none); O(n).
glm::dvec3 keyframeCentre(const EditorState& state);
// Turn the free camera by `degrees` about the vertical axis through `centre` (keyframeCentre, taken
// once: the benchmark's moving view, which must not walk the keys every frame it measures).
void orbitAroundPath(EditorState& state, const glm::dvec3& centre, double degrees);

}  // namespace app
