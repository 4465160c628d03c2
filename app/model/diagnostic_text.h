#pragma once
#include <cstddef>
#include <string>

#include "campath/diagnostic.h"

namespace app {

// A core diagnostic as the editor shows it, composed from its structured fields: the core counts
// keyframes and segments from 0, the editor from 1. A segment diagnostic reads
// "segment i+1 (keys i+1-i+2): ..." with the keys in its message numbered from 1 (the editor's
// own words for SegmentNeverArrives and SegmentTooSlow); key numbers wrap at `keyCount` (the
// document's keys), so a closed loop's closing segment n reads "keys n-1". A keyframe diagnostic
// reads "keyframe i+1, FIELD: message" (the editor's own words for InfeasibleDuration, naming the
// conflicting keys from 1). Anything else (file places, settings) reads as the CLI prints it.
std::string diagnosticDisplayText(const campath::Diagnostic& diagnostic, std::size_t keyCount);

}  // namespace app
