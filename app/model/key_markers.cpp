#include "model/key_markers.h"

#include <algorithm>
#include <cmath>

namespace app {

void thinKeyMarkers(const KeyTimes& keyTimes, double t0, double t1, double pixelsPerSecond, double minPixels,
                    std::size_t keep, std::vector<std::size_t>& out) {
    out.clear();
    const std::size_t n = keyTimes.size();
    if (n == 0 || !(t0 <= t1) || !std::isfinite(t0) || !std::isfinite(t1)) return;
    if (!(pixelsPerSecond > 0.0) || !std::isfinite(pixelsPerSecond)) return;
    const double gap = std::max(0.0, minPixels) / pixelsPerSecond;  // seconds between kept markers
    const bool keepVisible = keep < n && keyTimes[keep] >= t0 && keyTimes[keep] <= t1;
    const double keepTime = keepVisible ? keyTimes[keep] : 0.0;
    double last = -INFINITY;
    // Kept: a key at least `gap` after the last kept one, and not within `gap` before the kept key
    // still to come; the kept key always (it drops a neighbour kept just before it). Each step
    // finds the next kept key by binary search instead of visiting the keys in between.
    std::size_t i = keyTimes.lowerBound(t0);
    while (i < n) {
        const double ti = keyTimes[i];
        if (!(ti <= t1)) break;
        if (i == keep) {
            if (!out.empty() && out.back() != keep && ti - keyTimes[out.back()] < gap) out.pop_back();
            out.push_back(i);
            last = ti;
            ++i;
            continue;
        }
        if (ti - last < gap) {
            // The first key far enough from the last kept one (the kept key stops the jump).
            const std::size_t to = keepVisible && keep > i ? keep : n;
            i = keyTimes.partition(i + 1, to, [&](std::size_t j) { return keyTimes[j] - last < gap; });
            continue;
        }
        if (keepVisible && i < keep && keepTime - ti < gap) {
            i = keep;  // every key up to the kept one is within `gap` before it
            continue;
        }
        out.push_back(i);
        last = ti;
        ++i;
    }
}

}  // namespace app
