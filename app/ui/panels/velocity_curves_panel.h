#pragma once
#include "model/editor_state.h"

namespace app {

// The velocity curves (ImPlot) drawn into the current ImGui window at its available size: v(t)
// over the path (and s(t) on a right axis), key times marked, the playhead (drag it to scrub), a
// hover readout; pan with the left mouse, zoom with the wheel, double-click fits. Each key's point
// on v(t) drags up and down to set its velocity (>= 0; one undo step per drag; the velocity axis
// holds still meanwhile). A key whose velocity the path solves (hold, pinned duration, total
// duration) is drawn hollow in orange and does not drag; hovering it says why. With thousands of
// keys only points at least a few pixels apart are drawn, and the curves are sampled about once
// per two pixels of the visible range.
void drawVelocityCurvesContent(EditorState& state);

// The colour of the current key's point on the curve (tests find it in screen captures).
inline constexpr unsigned char kCurrentMarkerRgb[3] = {255, 196, 0};

}  // namespace app
