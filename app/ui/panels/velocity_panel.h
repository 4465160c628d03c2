#pragma once
#include "model/editor_state.h"

namespace app {

// The thesis' velocity window: one vertical slider per keyframe at the left, and at the right a
// plot of v(t) over the whole animation (and s(t) normalised), keyframe times marked, the
// playhead; drag a key's point to change its velocity, click elsewhere to scrub, hover for values.
// Drawn into the current window.
void drawVelocityContent(EditorState& state);

}  // namespace app
