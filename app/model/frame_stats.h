#pragma once
#include <vector>

namespace app {

// Summary of measured frame times, in milliseconds.
struct FrameStats {
    double medianMs = 0.0;
    double p95Ms = 0.0;
    double minMs = 0.0;
    double maxMs = 0.0;
    int frames = 0;
};

// Median, 95th percentile (nearest rank), min and max of `frameMs`; all zero when empty.
FrameStats summarizeFrameTimes(std::vector<double> frameMs);

}  // namespace app
