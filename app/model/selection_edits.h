#pragma once
#include <string>

#include "model/editor_state.h"
#include "model/keyframe_field.h"

namespace app {

// Edits of the selected keys (selectionTargets in document_edits.h: the selection, or the current
// key alone when nothing is selected). Each is one undo step through document_edits and leaves
// what it did in state.statusMessage; with no target keys it changes nothing and says so.

// The system clipboard, behind an interface so tests can use a fake (the app's is ImGui's, which
// the GLFW backend connects to glfwSetClipboardString / glfwGetClipboardString).
class Clipboard {
public:
    virtual ~Clipboard() = default;
    // The clipboard's text ("" when empty or not text).
    virtual std::string text() = 0;
    virtual void setText(const std::string& text) = 0;
};

// Ctrl+A: every key selected (the current key stays current). Esc / Alt+A: none selected (the
// current key stays current; multi-key edits then act on it alone). Not undo steps; a status message.
void selectAllKeyframes(EditorState& state);
void selectNoKeyframes(EditorState& state);

// Delete the target keys. The key after the first deleted one becomes current (the previous one
// at the end of the list) and the only selected key.
void deleteSelection(EditorState& state);
// Duplicate: copies of the target keys, in their order, inserted right after the last target key;
// the copies become the selection and the first copy current.
void duplicateSelection(EditorState& state);

// The target keys as clipboard text: the scene file's JSON (campath::serializeScene) of a document
// with the document's settings and just those keys, so it opens as a scene file. "" without keys.
std::string selectionClipboardText(const EditorState& state);
// Copy: the clipboard gets selectionClipboardText (not an edit: no undo step). Cut: copy, then
// delete as deleteSelection (one undo step).
void copySelection(EditorState& state, Clipboard& clipboard);
void cutSelection(EditorState& state, Clipboard& clipboard);
// Paste: the clipboard's text parsed as a scene file (campath::parseScene); its keyframes are
// inserted after the current key (at the start of an empty list), become the selection, the first
// of them current; the settings and scene of the text are ignored. Text that is not a scene file,
// or one without keys, is refused: nothing changes and the status bar shows the first parse error
// ("paste refused: clipboard:1:1: ..."). Returns whether keys were pasted.
bool pasteKeyframes(EditorState& state, Clipboard& clipboard);

// Set one field (Velocity, TangentLength, Fov or Roll; Position and LookAt are refused) of every
// target key to `value`, clamped as in the sheet (keyframe_field.h): one undo step. A NaN
// changes nothing. Returns the status message ("velocity of 3 keys set to 2").
std::string setFieldForSelection(EditorState& state, KeyField field, double value);
// The field's value over the target keys: the common value, or nullopt when they differ ("mixed")
// or there are none.
std::optional<double> commonFieldValue(const EditorState& state, KeyField field);

// Reverse the order of the target keys among the list places they occupy (the key in the first
// selected place swaps with the one in the last, and so on). Every key keeps its own position,
// look-at, velocity, tangent length, fov, roll and hold, so the camera passes the same places with
// the same views and speeds, in the opposite order. Pinned durations belong to segments: inside
// each run of adjacent reversed keys the pinned durations of its segments are reversed with them
// (the segment a->b keeps its duration as b->a); the last key of a run keeps the duration of the
// segment that leaves the run (the run's place in the path keeps its outgoing timing). The
// selection stays on the same places. Fewer than two targets: nothing to reverse.
void reverseSelection(EditorState& state);

}  // namespace app
