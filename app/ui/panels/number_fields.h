#pragma once
#include <initializer_list>
#include <optional>

#include "model/editor_state.h"

namespace app {

// Limits of the duration fields (seconds): a pinned segment or total duration is at least
// kMinDuration; durations and holds are at most kDurationLimit.
inline constexpr double kMinDuration = 1e-3;
inline constexpr double kDurationLimit = 1e6;
// A new pin's duration when there is none to start from (a segment of length 0, never arriving).
inline constexpr double kDefaultPin = 1.0;

// Clamp a typed value into [lo, hi]; when it was outside, say so in the status bar
// ("fov: value clamped to 179 deg"). Dragging never leaves the range; typing can.
void clampTyped(EditorState& s, const char* label, double& v, double lo, double hi, const char* unit);

// A drag field for a double in [lo, hi]; a typed value outside is clamped and the status bar says
// so (`unit` names its unit there, "" for none). Typed values apply on Enter, Tab or focus loss
// when the panel pushes ImGuiItemFlags_LiveEditOnInputScalar off. True when it changed `v`.
bool dragNumber(EditorState& s, const char* label, double& v, float speed, double lo, double hi, const char* format,
                const char* unit = "");

// A "pin" checkbox and a seconds field for an optional duration: unpinned, the field shows
// `computed` greyed; checking the box pins `computed` (or kDefaultPin when that is 0). True
// when `duration` changed.
bool optionalDuration(EditorState& s, const char* pinLabel, const char* fieldId, std::optional<double>& duration,
                      double computed);

// Width of a label column: the longest of `labels` at the current font size, plus the gap between
// a field and its label, so no label is clipped ("tangent lengt"); for PushItemWidth(-width).
float labelColumn(std::initializer_list<const char*> labels);

}  // namespace app
