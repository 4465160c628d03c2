#pragma once
#include "model/editor_state.h"
#include "ui/panels/panel_layout.h"

namespace app {

// The 3D viewport region: fly navigation (right mouse look, W/A/S/D/Q/E, Shift, wheel speed),
// orbit (middle drag or Alt+left drag), glyph picking, tangent-handle dragging, and the 2D
// overlay (key numbers, HUD). Fills state.viewport with this frame's camera for the 3D renderer.
// `seconds` is the wall time of the last frame.
void drawViewportPanel(EditorState& state, const PanelRect& rect, double seconds);

// The camera the viewport shows this frame: the free camera, or the path camera at the playback
// time when looking through it.
void updateViewportCamera(EditorState& state, const PanelRect& rect);

}  // namespace app
