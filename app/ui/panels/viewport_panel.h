#pragma once
#include <imgui.h>

#include "model/editor_state.h"

namespace app {

// The 3D viewport's content, drawn into the current window's whole content region: the 3D image
// (state.viewport.draw, called by a draw callback), fly navigation (right mouse look, W/A/S/D/Q/E, Shift, wheel speed),
// orbit (middle drag or Alt+left drag), glyph picking, tangent-handle dragging, and the 2D
// overlay (key numbers, HUD). Fills state.viewport with this frame's camera and rectangle for the
// 3D renderer. `seconds` is the wall time of the last frame.
void drawViewportContent(EditorState& state, double seconds);

// The frame the viewport window is closed or hidden behind another tab: nothing to draw.
void hideViewport(EditorState& state);

// The camera the viewport shows this frame over [pos, pos + size) (window coordinates): the free
// camera, or the path camera at the playback time when looking through it.
void updateViewportCamera(EditorState& state, ImVec2 pos, ImVec2 size);

}  // namespace app
