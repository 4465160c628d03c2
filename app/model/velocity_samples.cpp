#include "model/velocity_samples.h"

#include <algorithm>
#include <cmath>

namespace app {
namespace {

// Trapezoid steps from a key to a time within its segment: v(t) is a smooth ramp there.
constexpr int kDistanceSteps = 32;

void refreshKeys(VelocityPlotSamples& p, const campath::CameraPath& path, std::uint64_t revision, bool withDistances) {
    const std::size_t keys = path.keyframeCount();
    const bool distancesMissing = withDistances && p.keyDistances.size() != keys;
    if (p.keysRevision == revision && p.keyTimes.size() == keys && !distancesMissing) return;
    p.keysRevision = revision;
    p.keyTimes.resize(keys);
    for (std::size_t i = 0; i < keys; ++i) p.keyTimes[i] = path.keyframeTime(i);
    p.keyDistances.clear();
    if (!withDistances) return;
    p.keyDistances.resize(keys);
    double travelled = 0.0;
    for (std::size_t i = 0; i < keys; ++i) {
        p.keyDistances[i] = travelled;
        if (i < path.segmentCount()) travelled += path.segment(i).length;
    }
}

}  // namespace

double distanceAt(const VelocityPlotSamples& p, const campath::CameraPath& path, double t) {
    if (p.keyTimes.empty() || p.keyDistances.size() != p.keyTimes.size()) return 0.0;
    t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, path.duration());
    const auto after = std::upper_bound(p.keyTimes.begin(), p.keyTimes.end(), t);
    const std::size_t k = after == p.keyTimes.begin() ? 0 : static_cast<std::size_t>(after - p.keyTimes.begin()) - 1;
    const double from = p.keyTimes[k];
    double s = p.keyDistances[k];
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

void refreshVelocitySamples(VelocityPlotSamples& p, const campath::CameraPath& path, std::uint64_t revision,
                            double t0, double t1, int count, bool withDistances) {
    count = std::max(count, 2);
    const double duration = path.duration();
    refreshKeys(p, path, revision, withDistances);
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
