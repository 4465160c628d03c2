#include "model/key_markers.h"

#include <algorithm>
#include <cmath>

namespace app {

void thinKeyMarkers(const std::vector<double>& keyTimes, double t0, double t1, double pixelsPerSecond,
                    double minPixels, std::size_t keep, std::vector<std::size_t>& out) {
    out.clear();
    if (keyTimes.empty() || !(t0 <= t1) || !std::isfinite(t0) || !std::isfinite(t1)) return;
    if (!(pixelsPerSecond > 0.0) || !std::isfinite(pixelsPerSecond)) return;
    const double gap = std::max(0.0, minPixels) / pixelsPerSecond;  // seconds between kept markers
    const bool keepVisible = keep < keyTimes.size() && keyTimes[keep] >= t0 && keyTimes[keep] <= t1;
    const double keepTime = keepVisible ? keyTimes[keep] : 0.0;
    // The first key at or after t0 (times are sorted): the walk costs the visible keys only.
    const std::size_t first =
        static_cast<std::size_t>(std::lower_bound(keyTimes.begin(), keyTimes.end(), t0) - keyTimes.begin());
    double last = -INFINITY;
    for (std::size_t i = first; i < keyTimes.size() && keyTimes[i] <= t1; ++i) {
        if (i == keep) {
            // The kept key wins over a neighbour kept just before it.
            if (!out.empty() && out.back() != keep && keyTimes[i] - keyTimes[out.back()] < gap) out.pop_back();
            out.push_back(i);
            last = keyTimes[i];
            continue;
        }
        if (keyTimes[i] - last < gap) continue;
        // Leave room before the kept key still to come.
        if (keepVisible && i < keep && keepTime - keyTimes[i] < gap) continue;
        out.push_back(i);
        last = keyTimes[i];
    }
}

}  // namespace app
