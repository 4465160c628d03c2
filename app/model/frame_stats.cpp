#include "model/frame_stats.h"

#include <algorithm>
#include <cmath>

namespace app {

FrameStats summarizeFrameTimes(std::vector<double> frameMs) {
    FrameStats s;
    if (frameMs.empty()) return s;
    std::sort(frameMs.begin(), frameMs.end());
    const std::size_t n = frameMs.size();
    s.frames = static_cast<int>(n);
    s.medianMs = n % 2 ? frameMs[n / 2] : 0.5 * (frameMs[n / 2 - 1] + frameMs[n / 2]);
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
    s.p95Ms = frameMs[std::clamp<std::size_t>(rank, 1, n) - 1];
    s.minMs = frameMs.front();
    s.maxMs = frameMs.back();
    return s;
}

}  // namespace app
