#pragma once
#include <cstdint>

#include "campath/camera_path.h"
#include "model/editor_state.h"
#include "model/path_revision.h"

namespace app {

// Bring `samples` up to date for the path at `revision`: over the visible time range [t0, t1]
// clamped to [0, duration], `count` evenly spaced samples of v(t) and, when `withDistances`, of
// s(t) (distance travelled since t = 0) and the segment lengths s(t) is summed from. The plot asks
// for about one sample per two pixels of its width, so 10,000 keys cost no more than 10. Nothing
// is recomputed when revision, range, count and withDistances are those of the last call; after
// the update of a few keys only their segments' lengths are read again (O(log n) each), after a
// re-bake all of them.
//   count >= 2 (smaller is taken as 2); an empty path or one of duration 0 leaves no samples.
void refreshVelocitySamples(VelocityPlotSamples& samples, const campath::CameraPath& path, const PathRevision& revision,
                            double t0, double t1, int count, bool withDistances);

// s(t): the distance travelled at time t (seconds, clamped to the path) along `path`, integrated
// from the last key before t (found by binary search on the key times). Needs the samples'
// segment lengths up to date (refreshVelocitySamples with withDistances); 0 when they are not.
double distanceAt(const VelocityPlotSamples& samples, const campath::CameraPath& path, double t);

}  // namespace app
