#pragma once
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "campath/document.h"
#include "campath/keyframe.h"
#include "campath/path_settings.h"
#include "model/editor_state.h"

namespace app {

// Every change of the document goes through these functions: each keeps the baked path, its
// diagnostics and its revision (what the renderer uploads) up to date at once, and records undo steps. Panels
// read state.document and never write it.

// Replace the document (New, Open): rebakes, clears the undo history, marks it saved as `filePath`
// and watches that file for changes by other programs (state.disk).
void replaceDocument(EditorState& state, campath::Document document, const std::string& filePath);
// replaceDocument with the path already baked from `document` (`baked` is CameraPath(document),
// e.g. baked on a worker by model/loaded_document.h's loadAndBake): taken as the state's path
// instead of baking again; everything else (diagnostics, revision, history) as replaceDocument.
void replaceDocument(EditorState& state, campath::Document document, campath::CameraPath baked,
                     const std::string& filePath);
// Replace the document by a recovered copy of unsaved changes of `filePath` (empty: untitled): as
// replaceDocument, but it counts as unsaved until saved.
void restoreDocument(EditorState& state, campath::Document document, const std::string& filePath);
// File > Import: `document` (an imported path) becomes the open document as a new untitled,
// unsaved one, in one undo step: Undo brings the previous content back (untitled; Save As keeps it).
void importDocument(EditorState& state, campath::Document document);
// Re-bake the whole path from the document (after a structural edit or undo).
void rebuildPath(EditorState& state);

// A continuous edit (one drag, one typed value): beginWidgetEdit snapshots the document, the
// setKeyframe / setPathSettings calls in between note changes, endWidgetEdit records them as one
// undo step (none when nothing changed). See widget_edit.h for the ImGui glue.
void beginWidgetEdit(EditorState& state);
void endWidgetEdit(EditorState& state);
// Paths of more keys than this are checked (campath::checkDocument and the editor's warnings:
// O(n)) when a widget edit (a drag) ends rather than on each of its changes, so a drag frame costs
// O(log n) plus the changed segments; state.diagnosticsStale says so in between. Discrete edits
// (typing a value, insert, delete, undo) are checked at once whatever the length.
inline constexpr std::size_t kLiveDiagnosticsUpTo = 10000;
// Refreshes diagnostics and keyProblems when a drag left them stale (Save calls it first).
void refreshStaleDiagnostics(EditorState& state);

// Set key `index` (< size) to `key`: incremental re-bake of the segments that read it. Inside a
// widget edit this is part of its undo step, otherwise one undo step of its own; no change, no step.
void setKeyframe(EditorState& state, std::size_t index, const campath::Keyframe& key);
// Set several keys at once (indices[i] < size gets keys[i]; the spans have the same length; an
// index given twice: the last wins): one re-bake (incremental for the touched keys when they are
// few, else whole) and undo steps as for setKeyframe. Used by multi-key edits (gizmo, set for all).
void setKeyframes(EditorState& state, std::span<const std::size_t> indices, std::span<const campath::Keyframe> keys);
// Set the path settings (ease, speed profile, tangents, arc length, timing): full re-bake. Undo steps as
// for setKeyframe.
void setPathSettings(EditorState& state, const campath::PathSettings& settings);

// Each edit below is one undo step named for the status bar and undo ("delete key 4"), and
// leaves its result in state.statusMessage ("deleted key 4").

// The timeline's range and the velocity plot's axes fit the path in the next frame (as for a new
// document): their fitRequested flags.
void requestAxesFit(EditorState& state);

// Replace every key and the path settings at once (Path > New orbit...): one undo step named
// `label`, full re-bake; the first key becomes current and the only one selected, and the axes
// refit (requestAxesFit). No change, no step (and no refit).
void replaceKeyframes(EditorState& state, std::vector<campath::Keyframe> keys, const campath::PathSettings& settings,
                      const std::string& label);
// A structural edit of the key list as a whole (delete, duplicate, paste, reverse of a selection;
// model/selection_edits.h): `keys` replaces the document's keyframe list (its current key
// included) in one undo step named `label`; then exactly `selected` (indices into the new list) is
// the selection; when the path's end was in the timeline's view and now runs past it (new keys
// out of view) the axes refit. No change, no step: returns whether the document changed.
bool replaceKeyframeList(EditorState& state, campath::KeyframeList keys, const std::string& label,
                         std::vector<std::size_t> selected);

// Insert: a key on the path halfway in time along the segment after the current one (see
// path_insertion.h); it becomes current. False (and a status message) with fewer than 2 keys.
bool insertKeyframeOnPath(EditorState& state);
// Insert empty (the thesis' Insert): an all-zero keyframe after the current one (it becomes
// current); editorWarnings() flags it while it stays degenerate. Delete: remove the current key
// (nothing when there is none).
void insertEmptyKeyframe(EditorState& state);
void deleteCurrentKeyframe(EditorState& state);

// Ctrl+N: insert after the current key a keyframe captured from the free camera (see
// keyframe_capture.h); it becomes current. Refused (false, a status message naming the key) when
// the free camera has the current key's pose (hasSamePose). Ctrl+U: set the current key's
// position and lookAt from the free camera (nothing when there is no key).
bool insertKeyframeFromView(EditorState& state);
void updateKeyframeFromView(EditorState& state);

// The editor's warnings on top of campath::checkDocument (the CLI's check): a key whose look-at
// is its own position (the all-zero key of Insert empty) has no view direction. Warnings only:
// the editor and the CLI agree on the errors.
campath::Diagnostics editorWarnings(const campath::Document& document);

// Undo / redo one step (no-ops when there is none); returns whether something changed. The status
// says which: undid "velocity of key 2".
bool undoEdit(EditorState& state);
bool redoEdit(EditorState& state);

// Make key `index` current and the only selected key (navigation: not an undo step, not an
// unsaved change); ignored when index >= size.
void selectKeyframe(EditorState& state, std::size_t index);
// A click on key `index` in any view (see SelectClick): updates the selection; Replace and Extend
// make the key current, Toggle makes it current when it becomes selected. Ignored when index >= size.
void clickKeyframe(EditorState& state, std::size_t index, SelectClick kind);
// Set the selection to `indices` (box select, Ctrl+A; indices >= size are dropped); the current key
// stays current when it is among them, else the first of them becomes current. `add`: add to the
// selection instead (Shift+box).
void selectKeyframes(EditorState& state, std::vector<std::size_t> indices, bool add = false);
// What a multi-key edit acts on: the selected keys, ascending; the current key alone when nothing
// is selected; empty without keys.
std::vector<std::size_t> selectionTargets(const EditorState& state);
// A step of the keyframe navigation (Home, Page Up, Page Down, End).
enum class KeyStep { First, Previous, Next, Last };
// Make the first / previous / next / last key current (nothing at the ends or without keys).
void stepSelection(EditorState& state, KeyStep step);

// The document was written to `filePath` (Save, Save As; end a running widget edit first): it is
// now the document's file and has no unsaved changes.
void markSaved(EditorState& state, const std::string& filePath);

// Scene > ... and File > Open scene: set (or, with nullopt, clear: the test scene) the document's
// "scene" reference -- file, up axis, scale, translate. One undo step; no change, no step. Also ends
// a --scene override, so the document's choice is what the viewport shows.
void setSceneReference(EditorState& state, const std::optional<campath::SceneReference>& scene);

// Distance from the free camera to the scene point at the centre of the view, if any.
std::optional<double> focusDistance(const EditorState& state);

}  // namespace app
