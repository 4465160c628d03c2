#pragma once
#include <cstddef>
#include <optional>

#include "campath/diagnostic.h"
#include "campath/path_settings.h"

namespace campath {

// Most memory a bake may take for its arc-length tables (bytes): 1 GiB. A document whose tables
// would need more is refused (validateDocument, Code::OverBudget) before anything is allocated,
// so a small file cannot make the CLI or the editor allocate gigabytes and die of bad_alloc.
inline constexpr double kMaxBakeBytes = 1024.0 * 1024.0 * 1024.0;
// Bytes of one arc-length table entry (a breakpoint u and its arc length s, two doubles).
inline constexpr double kArcLengthEntryBytes = 16.0;

// Memory (bytes) the arc-length tables of `segmentCount` segments need with `settings`, counting
// what the settings force: (arcLengthSamples + 1) entries per segment for `table` and
// `tableLerp`; the adaptive methods (a few entries per segment, at most 2,048) count as 0.
double estimatedTableBytes(const PathSettings& settings, std::size_t segmentCount);

// The largest arcLengthSamples in [1, settings.arcLengthSamples] whose tables for `segmentCount`
// segments fit in kMaxBakeBytes (settings.arcLengthSamples itself when the budget holds).
int affordableArcLengthSamples(const PathSettings& settings, std::size_t segmentCount);

// An OverBudget error on "settings.arcLengthSamples" when the tables of `segmentCount` segments
// would exceed kMaxBakeBytes, e.g. "100000 samples x 8000 segments needs ~12.8 GB, over the
// 1 GiB budget (at most 671 samples for 8000 segments)"; nullopt when they fit.
std::optional<Diagnostic> checkBakeBudget(const PathSettings& settings, std::size_t segmentCount);

}  // namespace campath
