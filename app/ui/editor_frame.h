#pragma once
#include "model/editor_state.h"
#include "ui/editor_ui.h"

namespace app {

// Build one frame of the editor's GUI (between ImGui::NewFrame and ImGui::Render): shortcuts,
// playback clock, menu, toolbar and status strips, the dock space with the open panels (the
// default layout built on first use and on Window > Reset layout), dialogs. `seconds` is the wall time since
// the previous frame. Fills state.viewport for the 3D renderer.
void buildEditorFrame(EditorState& state, EditorUi& ui, double seconds);

}  // namespace app
