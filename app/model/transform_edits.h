#pragma once
#include <cstddef>
#include <optional>
#include <span>

#include "campath/diagnostic.h"
#include "campath/keyframe.h"
#include "campath/keyframe_list.h"
#include "model/editor_state.h"
#include "model/transform_tool.h"

namespace app {

// Move, rotate and uniformly scale the selected keys (the viewport's gizmo, dragging a glyph,
// Edit > Transform selection...). GUI-free: the viewport turns mouse drags into KeyTransforms.

// Problems of `t` for the dialog: a non-finite value, a scale outside (0, kMaxTransformScale] or
// below 1 / kMaxTransformScale, a zero axis with a non-zero angle. nullopt when usable. The
// Diagnostic's field names the value ("scale", "axis", "offset[1]", "angle").
std::optional<campath::Diagnostic> checkTransform(const KeyTransform& t);

// p -> pivot + scale * R * (p - pivot) + offset (t must pass checkTransform).
glm::dvec3 transformPoint(const KeyTransform& t, const glm::dvec3& pivot, const glm::dvec3& p);

// `key` moved by `t` about `pivot`: its position, its look-at point with it unless `keepLookAt`
// (then the key keeps looking at the same point), its tangent length times the scale (at most
// campath::kMaxTangentLength). Velocity, fov, roll, duration and hold stay.
campath::Keyframe transformKey(const campath::Keyframe& key, const KeyTransform& t, const glm::dvec3& pivot,
                               bool keepLookAt);

// Mean position of keys[indices] (indices < keys.size(); others are skipped); the origin when none.
glm::dvec3 selectionCentre(const campath::KeyframeList& keys, std::span<const std::size_t> indices);

// The point `pivot` names for keys[indices]: their centre, the current key's position (the
// centre when there is no key), or `point`.
glm::dvec3 pivotPosition(const campath::KeyframeList& keys, std::span<const std::size_t> indices,
                         TransformPivot pivot, const glm::dvec3& point);

// `t` snapped: each offset component to a multiple of steps.translate, the angle to a multiple of
// steps.rotateDegrees, the scale to a multiple of steps.scale (at least one step). A step <= 0 or
// not finite leaves that part as it is.
KeyTransform snapTransform(const KeyTransform& t, const SnapSteps& steps);

// A drag of the gizmo (or of a key's glyph): beginTransformDrag fixes the keys (selectionTargets)
// and the pivot (state.transform.pivot) and begins a widget edit; each dragTransform sets those
// keys to their state at the start moved by `total` (the whole transform since the start, so the
// keys never drift); endTransformDrag ends it: one undo step (none when nothing moved). False
// from begin without keys. `lookAtOnly`: move only the current key's look-at point (its handle).
bool beginTransformDrag(EditorState& state, bool lookAtOnly = false);
void dragTransform(EditorState& state, const KeyTransform& total);
void endTransformDrag(EditorState& state);

// Edit > Transform selection...: `t` about the pivot of state.transform on selectionTargets, one
// undo step. A Diagnostic (and nothing changed) when checkTransform refuses `t`.
std::optional<campath::Diagnostic> applyTransform(EditorState& state, const KeyTransform& t);

}  // namespace app
