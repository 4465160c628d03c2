#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "campath/document.h"
#include "campath/keyframe.h"
#include "model/editor_state.h"

namespace app {

// Every change of the document goes through these functions: each keeps the baked path, its
// diagnostics and the renderer's change marks up to date at once, and records undo steps.

// Replace the document (New, Open): rebakes, clears the undo history, marks it saved as `filePath`
// and watches that file for changes by other programs (state.disk).
void replaceDocument(EditorState& state, campath::Document document, const std::string& filePath);
// Re-bake the whole path from the document (after a structural edit or undo).
void rebuildPath(EditorState& state);

// A discrete edit (insert, delete, a setting): records one undo step, applies `edit`, rebakes.
void applyEdit(EditorState& state, const std::function<void(campath::Document&)>& edit);

// A continuous edit (one drag, one typed value): beginWidgetEdit snapshots the document, the
// setKeyframe calls in between note changes, endWidgetEdit records them as one undo step (none
// when nothing changed). See widget_edit.h for the ImGui glue.
void beginWidgetEdit(EditorState& state);
void endWidgetEdit(EditorState& state);

// Set key `index` to `key` (same count and settings): incremental re-bake. Records no undo step
// (use inside a tracked widget edit or applyEdit).
void setKeyframe(EditorState& state, std::size_t index, const campath::Keyframe& key);

// Ctrl+N: insert after the current key a keyframe captured from the free camera (see
// keyframe_capture.h); it becomes current. Ctrl+U: set the current key's position and lookAt from
// the free camera (nothing when there is no key).
void insertKeyframeFromView(EditorState& state);
void updateKeyframeFromView(EditorState& state);

// Undo / redo one step (no-ops when there is none); returns whether something changed.
bool undoEdit(EditorState& state);
bool redoEdit(EditorState& state);

// Make key `index` current (navigation: not an undo step, not an unsaved change).
void selectKeyframe(EditorState& state, std::size_t index);

// Distance from the free camera to the scene point at the centre of the view, if any.
std::optional<double> focusDistance(const EditorState& state);

}  // namespace app
