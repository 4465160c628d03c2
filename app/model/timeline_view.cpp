#include "model/timeline_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "campath/keyframe_list.h"

namespace app {

double timelineX(const TimelineView& v, double width, double t) { return (t - v.t0) / (v.t1 - v.t0) * width; }

double timelineTime(const TimelineView& v, double width, double x) { return v.t0 + x / width * (v.t1 - v.t0); }

void fitTimeline(TimelineView& v, double duration) {
    if (!(duration > 0.0) || !std::isfinite(duration)) {
        v.t0 = -0.1, v.t1 = 1.0;
        return;
    }
    const double margin = std::max(duration * 0.03, 1e-4);
    v.t0 = -margin;
    v.t1 = duration + margin;
}

void zoomTimeline(TimelineView& v, double anchor, double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor) || !std::isfinite(anchor)) return;
    const double span = std::clamp((v.t1 - v.t0) / factor, 1e-3, 1e7);
    const double share = (anchor - v.t0) / (v.t1 - v.t0);
    v.t0 = anchor - share * span;
    v.t1 = v.t0 + span;
}

void panTimeline(TimelineView& v, double dt) {
    if (!std::isfinite(dt)) return;
    v.t0 += dt;
    v.t1 += dt;
}

double rulerStep(double span, double width, double minPixels) {
    if (!(span > 0.0) || !(width > 0.0) || !(minPixels > 0.0) || !std::isfinite(span)) return 1.0;
    const double least = span * minPixels / width;  // seconds between ticks minPixels apart
    const double p = std::pow(10.0, std::floor(std::log10(least)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= least) return m * p;
    return 10.0 * p;
}

std::vector<RulerTick> rulerTicks(double t0, double t1, double width, double minPixels) {
    std::vector<RulerTick> ticks;
    if (!(t1 > t0) || !(width > 0.0) || !std::isfinite(t0) || !std::isfinite(t1)) return ticks;
    const double step = rulerStep(t1 - t0, width, minPixels);
    const double minor = step / 5.0;
    const long long first = static_cast<long long>(std::ceil(t0 / minor));
    const long long last = static_cast<long long>(std::floor(t1 / minor));
    if (last - first > 100000) return ticks;  // cannot happen with minPixels > 0; a guard
    for (long long k = first; k <= last; ++k) ticks.push_back({static_cast<double>(k) * minor, k % 5 == 0});
    return ticks;
}

long long frameAt(double t, double fps) {
    if (!std::isfinite(t) || !(fps > 0.0)) return 0;
    return std::llround(t * fps);
}

std::string rulerLabel(double t, double step, double fps) {
    if (!std::isfinite(t) || !std::isfinite(step) || !(step > 0.0)) return {};
    // Decimals of the step (0.25 -> 2, 5 -> 0), at most 6: the labels are then exact multiples.
    int decimals = 0;
    for (double s = step; decimals < 6 && std::abs(s - std::round(s)) > 1e-9 * std::max(1.0, std::abs(s)); s *= 10.0)
        ++decimals;
    const double shown = std::abs(t) < 0.5 * step ? 0.0 : t;
    char label[64];
    std::snprintf(label, sizeof label, "%.*fs  f%lld", decimals, shown, frameAt(t, fps));
    return label;
}

double rulerLabelPixels(double t0, double t1, double width, double minPixels, double fps, double charPixels,
                        double gapPixels) {
    if (!(t1 > t0) || !(width > 0.0) || !std::isfinite(t0) || !std::isfinite(t1)) return minPixels;
    double pixels = minPixels;
    // A wider spacing gives a coarser step and shorter or equal labels, so a few passes settle.
    for (int pass = 0; pass < 4; ++pass) {
        const double step = rulerStep(t1 - t0, width, pixels);
        // The longest labels are at the ends of the range (most digits, a minus sign).
        const std::size_t chars = std::max(rulerLabel(std::floor(t0 / step) * step, step, fps).size(),
                                           rulerLabel(std::ceil(t1 / step) * step, step, fps).size());
        const double needed = static_cast<double>(chars) * charPixels + gapPixels;
        if (step / (t1 - t0) * width >= needed) break;
        pixels = std::max(pixels, needed);
    }
    return pixels;
}

std::size_t hitKey(const TimelineView& v, double width, const KeyTimes& keyTimes, double x, double radius) {
    if (keyTimes.empty() || !(width > 0.0)) return campath::KeyframeList::npos;
    const double t = timelineTime(v, width, x);
    const double dt = radius / width * (v.t1 - v.t0);
    if (!std::isfinite(t) || !(dt >= 0.0)) return campath::KeyframeList::npos;
    // Keys in [t - dt, t + dt]: the nearest wins, the later one on a tie (it is drawn on top).
    // The nearest at or after t is the last key sharing the first such key's time; before t, the
    // last key before it.
    const std::size_t lo = keyTimes.lowerBound(t - dt);
    const std::size_t hi = keyTimes.upperBound(t + dt);
    if (lo >= hi) return campath::KeyframeList::npos;
    const std::size_t atOrAfter = keyTimes.partition(lo, hi, [&](std::size_t i) { return keyTimes[i] < t; });
    std::size_t best = campath::KeyframeList::npos;
    double bestDistance = std::numeric_limits<double>::infinity();
    if (atOrAfter > lo) best = atOrAfter - 1, bestDistance = std::abs(keyTimes[best] - t);
    if (atOrAfter < hi) {
        const double tAfter = keyTimes[atOrAfter];
        const std::size_t lastSame = keyTimes.partition(atOrAfter, hi, [&](std::size_t i) { return !(tAfter < keyTimes[i]); }) - 1;
        if (std::abs(tAfter - t) <= bestDistance) best = lastSame;
    }
    return best;
}

std::vector<std::size_t> keysInTimeRange(const KeyTimes& keyTimes, double ta, double tb) {
    if (ta > tb) std::swap(ta, tb);
    std::vector<std::size_t> out;
    const std::size_t lo = keyTimes.lowerBound(ta);
    const std::size_t hi = keyTimes.upperBound(tb);
    for (std::size_t i = lo; i < hi; ++i) out.push_back(i);
    return out;
}

Retime retimeKeys(const std::vector<campath::Keyframe>& keys, const std::vector<double>& arrival, double period,
                  bool closed, const std::vector<std::size_t>& movedIn, double dt, bool keepRest) {
    Retime out;
    const std::size_t n = keys.size();
    if (n < 2 || arrival.size() != n || !std::isfinite(dt) || !std::isfinite(period)) return out;
    std::vector<char> moved(n, 0);
    std::size_t lastMoved = 0;
    bool any = false;
    for (const std::size_t i : movedIn)
        if (i > 0 && i < n) moved[i] = 1, lastMoved = std::max(lastMoved, i), any = true;
    if (!any) return out;
    // What moves: the dragged keys, and with a plain drag every key after the last of them (and the
    // end of a closed path's closing segment).
    std::vector<char> shifts = moved;
    if (!keepRest)
        for (std::size_t i = lastMoved + 1; i < n; ++i) shifts[i] = 1;
    const bool endShifts = !keepRest;
    auto hold = [&](std::size_t i) { return std::max(0.0, keys[i].hold); };
    // Clamp dt: a segment with one end moving and the other fixed keeps >= kMinSegmentSeconds.
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    const std::size_t segments = closed ? n : n - 1;
    for (std::size_t j = 0; j < segments; ++j) {
        const std::size_t b = j + 1 < n ? j + 1 : 0;
        const bool startMoves = shifts[j] != 0;
        const bool endMoves = b == 0 ? endShifts : shifts[b] != 0;
        if (startMoves == endMoves) continue;
        const double end = b == 0 ? period : arrival[b];
        const double room = end - arrival[j] - hold(j) - kMinSegmentSeconds;  // motion time beyond the least
        if (endMoves) lo = std::max(lo, -room);  // the end moves earlier by at most room
        else hi = std::min(hi, room);            // the start moves later by at most room
    }
    // No shift (dt = 0) is always allowed, even when a segment is already shorter than the least.
    dt = std::clamp(dt, std::min(lo, 0.0), std::max(hi, 0.0));
    out.dt = dt;
    auto newArrival = [&](std::size_t i) { return arrival[i] + (shifts[i] ? dt : 0.0); };
    const double newEnd = period + (endShifts ? dt : 0.0);
    // Pin the segments on both sides of each moved key.
    std::vector<char> pin(n, 0);
    for (std::size_t i = 1; i < n; ++i) {
        if (!moved[i]) continue;
        pin[i - 1] = 1;
        if (i + 1 < n || closed) pin[i] = 1;
    }
    for (std::size_t j = 0; j < n; ++j) {
        if (!pin[j]) continue;
        const std::size_t b = j + 1 < n ? j + 1 : 0;
        const double end = b == 0 ? newEnd : newArrival(b);
        const double motion = std::max(kMinSegmentSeconds, end - newArrival(j) - hold(j));
        campath::Keyframe k = keys[j];
        k.duration = std::min(motion, campath::kMaxDuration);
        out.indices.push_back(j);
        out.keys.push_back(k);
    }
    return out;
}

}  // namespace app
