#pragma once
#include "model/editor_state.h"
#include "ui/editor_ui.h"

namespace app {

// The main menu bar (File, Edit, View, Playback, Help). Returns its height in pixels.
float drawMainMenu(EditorState& state, EditorUi& ui);

}  // namespace app
