#pragma once
#include <cstddef>
#include <string>

#include "model/editor_state.h"

namespace app {

// Dragging a key's marker on the velocity curve up and down: one drag is one undo step, and the
// velocity stays in [0, campath::kMaxVelocity]. The drag's key is state.velocityView.dragKey while
// state.velocityView.dragging.

// Why key `key`'s velocity cannot be dragged on the curve, "" when it can: the path does not use
// the user's value there because the key rests (a hold), a segment next to it has a pinned
// duration, or the total duration is set (the velocity is then solved, docs/timing.md). A key out
// of range gives a reason too.
std::string velocityLockReason(const EditorState& state, std::size_t key);

// Start dragging key `key` (it becomes current and a widget edit begins). False, and nothing
// changes, when the key is out of range, locked (velocityLockReason) or a drag is running.
bool beginVelocityDrag(EditorState& state, std::size_t key);
// Set the dragged key's velocity to `velocity` (units/s) clamped to [0, kMaxVelocity]; the path is
// re-baked at once. Ignored without a drag, or when `velocity` is NaN. Returns the value set.
double dragVelocity(EditorState& state, double velocity);
// End the drag: the changes since beginVelocityDrag become one undo step (none when nothing
// changed). Nothing without a drag.
void endVelocityDrag(EditorState& state);

}  // namespace app
