#pragma once
#include <optional>
#include <string>

#include "model/editor_state.h"

namespace app {

// What a benchmark run (--bench-frames N --bench-edit WHAT) edits in every frame, besides turning
// the view: nothing, the velocity of one key, as a drag of its marker on the curve does, or a
// translate of every key, as a drag of the viewport's gizmo does.
enum class BenchEdit { None, Velocity, Gizmo };

// "velocity" -> Velocity, "gizmo" -> Gizmo; anything else nullopt.
std::optional<BenchEdit> parseBenchEdit(const std::string& name);

// One frame's edit of benchmark run `edit` (frame >= 0): for Velocity, frame 0 begins a drag of
// the marker of the first draggable key from the middle of the path on (none: nothing happens),
// and every frame sets its velocity to a new value (its own value times 0.5 .. 1.5, never the
// same twice in a row), so the path is re-baked and the curves re-sampled each frame. For Gizmo,
// frame 0 selects every key and begins a gizmo drag (transform_edits.h), and every frame moves
// them by a new offset from their start (the same dragTransform the gizmo calls).
void benchEditFrame(EditorState& state, BenchEdit edit, int frame);
// The end of the run: the drag becomes one undo step.
void endBenchEdit(EditorState& state);

}  // namespace app
