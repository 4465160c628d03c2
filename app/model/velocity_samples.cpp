#include "model/velocity_samples.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "model/key_times.h"

namespace app {
namespace {

// Trapezoid steps from a key to a time within its segment: v(t) is a smooth ramp there.
constexpr int kDistanceSteps = 32;

// Segments whose length may change with key k: CameraPath::updateKeyframe re-bakes k - 3 .. k + 2.
constexpr std::size_t kSegmentsBefore = 3, kSegmentsAfter = 2;

void refreshLengths(VelocityPlotSamples& p, const campath::CameraPath& path, const PathRevision& revision) {
    const std::size_t segments = path.segmentCount();
    if (p.lengthsRevision == revision.current() && p.segmentLengths.size() == segments) return;
    const std::optional<KeyRange> changed =
        p.lengthsRevision == 0 || p.segmentLengths.size() != segments ? std::nullopt
                                                                       : revision.keysChangedSince(p.lengthsRevision);
    const bool some = p.lengthsRevision != 0 && p.segmentLengths.size() == segments &&
                      !revision.rebuiltSince(p.lengthsRevision);
    // A closed path's keys near the seam re-bake segments at its other end: read all of them.
    const bool nearSeam = changed && path.settings().closed &&
                          (changed->first < kSegmentsBefore || changed->last + kSegmentsBefore >= segments);
    p.lengthsRevision = revision.current();
    if (some && !changed) return;  // nothing changed
    if (some && !nearSeam) {
        const std::size_t first = changed->first >= kSegmentsBefore ? changed->first - kSegmentsBefore : 0;
        const std::size_t end = std::min(changed->last + kSegmentsAfter + 1, segments);
        for (std::size_t i = first; i < end; ++i) p.segmentLengths.set(i, path.segment(i).length);
        return;
    }
    std::vector<double> lengths(segments);
    for (std::size_t i = 0; i < segments; ++i) lengths[i] = path.segment(i).length;
    p.segmentLengths.assign(lengths);
}

}  // namespace

double distanceAt(const VelocityPlotSamples& p, const campath::CameraPath& path, double t) {
    const std::size_t keys = path.keyframeCount();
    if (keys == 0 || p.lengthsRevision == 0 || p.segmentLengths.size() != path.segmentCount()) return 0.0;
    t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, path.duration());
    const KeyTimes times(path);
    const std::size_t after = times.upperBound(t);
    const std::size_t k = after == 0 ? 0 : after - 1;
    const double from = times[k];
    double s = p.segmentLengths.prefix(k);
    if (!(t > from)) return s;
    const double h = (t - from) / kDistanceSteps;
    double previous = path.speedAt(from);
    for (int j = 1; j <= kDistanceSteps; ++j) {
        const double v = path.speedAt(from + h * j);
        s += 0.5 * (previous + v) * h;
        previous = v;
    }
    return s;
}

void refreshVelocitySamples(VelocityPlotSamples& p, const campath::CameraPath& path, const PathRevision& pathRevision,
                            double t0, double t1, int count, bool withDistances) {
    count = std::max(count, 2);
    const double duration = path.duration();
    const std::uint64_t revision = pathRevision.current();
    if (withDistances) refreshLengths(p, path, pathRevision);
    if (path.keyframeCount() < 2 || !(duration > 0.0)) {
        p.curveRevision = revision;
        p.times.clear();
        p.speeds.clear();
        p.distances.clear();
        return;
    }
    if (!std::isfinite(t0) || !std::isfinite(t1) || !(t0 < t1)) t0 = 0.0, t1 = duration;
    t0 = std::clamp(t0, 0.0, duration);
    t1 = std::clamp(t1, 0.0, duration);
    if (!(t0 < t1)) t0 = 0.0, t1 = duration;  // the view is beside the path: sample all of it
    const std::size_t n = static_cast<std::size_t>(count);
    if (p.curveRevision == revision && p.t0 == t0 && p.t1 == t1 && p.times.size() == n &&
        (p.distances.size() == n) == withDistances)
        return;
    p.curveRevision = revision;
    p.t0 = t0;
    p.t1 = t1;
    p.times.resize(n);
    p.speeds.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
        p.times[j] = j + 1 == n ? t1 : t0 + (t1 - t0) * static_cast<double>(j) / static_cast<double>(n - 1);
        p.speeds[j] = path.speedAt(p.times[j]);
    }
    p.distances.clear();
    if (!withDistances) return;
    // s(t0) from the key before it, then the trapezoid rule over the samples; held at the total
    // length at most (the rule may overshoot by its rounding).
    p.distances.resize(n);
    p.distances[0] = distanceAt(p, path, t0);
    for (std::size_t j = 1; j < n; ++j)
        p.distances[j] = p.distances[j - 1] + 0.5 * (p.speeds[j - 1] + p.speeds[j]) * (p.times[j] - p.times[j - 1]);
}

}  // namespace app
