#pragma once
#include <cstddef>
#include <vector>

#include "model/key_times.h"

namespace app {

// Which key markers a plot draws when thousands of keys share its width: walking the keys in time
// order, a key is kept when it lies at least `minPixels` to the right of the last kept one, so
// markers never pile up (10,000 keys on a 900-pixel plot draw about 900 / minPixels of them).
// The walk jumps over the skipped keys by binary search: O(kept markers x log n) reads of the times,
// whatever the number of keys in view.
//   keyTimes        time of each key (seconds), non-decreasing (CameraPath::keyframeTime)
//   t0, t1          the visible time range (seconds); keys outside it are skipped (t0 <= t1)
//   pixelsPerSecond plot width / (t1 - t0) (> 0; a non-positive or non-finite value keeps none)
//   minPixels       least distance between kept markers (pixels, >= 0)
//   keep            a key drawn whatever its neighbours (the current one; npos or out of range: none)
// The result (ascending key indices) replaces `out`; `keep` is in it when it lies in [t0, t1],
// and a kept neighbour closer than minPixels is then dropped instead.
void thinKeyMarkers(const KeyTimes& keyTimes, double t0, double t1, double pixelsPerSecond,
                    double minPixels, std::size_t keep, std::vector<std::size_t>& out);

}  // namespace app
