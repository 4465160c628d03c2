#pragma once
#include <optional>

namespace app {

// Limits of the duration fields (seconds): a pinned segment or total duration is at least
// kMinDuration; durations and holds are at most kDurationLimit.
inline constexpr double kMinDuration = 1e-3;
inline constexpr double kDurationLimit = 1e6;
// A new pin's duration when there is none to start from (a segment of length 0, never arriving).
inline constexpr double kDefaultPin = 1.0;

// A drag field for a double clamped to [lo, hi] (typed values too). True when it changed `v`.
bool dragNumber(const char* label, double& v, float speed, double lo, double hi, const char* format);

// A "pin" checkbox and a seconds field for an optional duration: unpinned, the field shows
// `computed` greyed; checking the box pins `computed` (or kDefaultPin when that is 0). True
// when `duration` changed.
bool optionalDuration(const char* pinLabel, const char* fieldId, std::optional<double>& duration, double computed);

}  // namespace app
