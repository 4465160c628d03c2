#pragma once
#include <cstdint>

#include "campath/camera_path.h"
#include "model/editor_state.h"

namespace app {

// Bring `samples` up to date for the path at revision `revision`: the key times (every key) and,
// over the visible time range [t0, t1] clamped to [0, duration], `count` evenly spaced samples of
// v(t) and, when `withDistances`, of s(t) (distance travelled since t = 0). The plot asks for
// about one sample per two pixels of its width, so 10,000 keys cost no more than 10. Nothing is
// recomputed when revision, range, count and withDistances are those of the last call.
//   count >= 2 (smaller is taken as 2); an empty path or one of duration 0 leaves no samples.
void refreshVelocitySamples(VelocityPlotSamples& samples, const campath::CameraPath& path, std::uint64_t revision,
                            double t0, double t1, int count, bool withDistances);

// s(t) from the samples' key distances: the distance travelled at time t (seconds, clamped to the
// path) along `path`, integrated from the last key before t. Needs keyDistances up to date.
double distanceAt(const VelocityPlotSamples& samples, const campath::CameraPath& path, double t);

}  // namespace app
