#pragma once
#include "model/editor_state.h"

namespace app {

// The timeline drawn into the current ImGui window: a ruler in seconds with frame numbers at `fps`
// (the export's frame rate), every key as a marker at its arrival time (selected ones highlighted,
// the current one amber), holds as bars after their key, pinned segments as an orange line under
// the lane, and the playhead (pink; click or drag in the ruler to scrub). Click a marker: select
// (Shift extends, Ctrl toggles); drag it in time: the selected keys move by the same dt and the
// segments on both sides get pinned durations (model/timeline_view.h retimeKeys; plain drag: the
// later keys move too, Alt-drag: only these keys), one undo step per drag. Left drag on empty
// lane: box select (Shift adds). Wheel: zoom about the mouse; middle drag: pan; double-click on
// empty space: fit. Fits itself to the path when another document is opened.
void drawTimelineContent(EditorState& state, double fps);

// Colours of markers (tests find them in screen captures).
inline constexpr unsigned char kTimelineSelectedRgb[3] = {80, 170, 255};
inline constexpr unsigned char kTimelineCurrentRgb[3] = {255, 150, 20};

}  // namespace app
