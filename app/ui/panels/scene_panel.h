#pragma once
#include <string>

#include "model/editor_state.h"
#include "ui/editor_ui.h"

namespace app {

// The user's scene in the UI: File > Open scene... (its file browser), the Scene menu (Use test
// scene, Up axis, Scale, Point size), files dropped on the window, and its line in the status bar.
// Every document change goes through setSceneReference (undoable).

// The Scene menu's items (call between BeginMainMenuBar and EndMainMenuBar).
void drawSceneMenu(EditorState& state, EditorUi& ui);
// The File menu's "Open scene..." item.
void drawOpenSceneItem(EditorState& state, EditorUi& ui);
// The model browser's modal; once per frame outside any menu.
void drawSceneDialogs(EditorState& state, EditorUi& ui);
// A file dropped on the window: a .json opens as the document (after the unsaved-changes prompt),
// anything else is loaded as the scene.
void openDroppedFile(EditorState& state, EditorUi& ui, const std::string& path);
// The status bar's scene text: "Loading F... 42%", or "F: N triangles, M points, bounds
// [..] - [..], loaded in S s", or the warning of a missing scene; "" for the test scene.
std::string sceneStatusText(const EditorState& state);
// True when sceneStatusText is a warning (a missing or unreadable scene file).
bool sceneStatusIsWarning(const EditorState& state);

}  // namespace app
