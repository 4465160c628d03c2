#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "campath/camera_path.h"
#include "campath/keyframe.h"
#include "model/key_times.h"
#include "model/timed_keys.h"

namespace app {

// The timeline panel's GUI-free state and mathematics (ui/panels/timeline_panel.h draws it): the
// visible time range, and a drag in progress. Times are seconds on the path's clock (keyframeTime).
struct TimelineView {
    double t0 = 0.0, t1 = 1.0;  // the visible time range (seconds), t1 > t0
    bool fitRequested = true;   // fit the range to the path in the next frame (new document)
    std::string fittedFile;     // the document file the range was last fitted for

    enum class Drag { None, Keys, Playhead, Box, Pan };
    Drag drag = Drag::None;
    bool keepRest = false;                  // Alt held in the last drag step: only the dragged keys move (retimeKeys)
    double grabTime = 0.0;                  // time under the mouse when the drag began (seconds)
    bool boxAdd = false;                    // Shift-box: add to the selection
    std::vector<std::size_t> dragKeys;      // the keys being dragged, ascending
    std::vector<campath::Keyframe> baseKeys;  // the document's keys when the drag began
    std::vector<double> baseArrival;        // their arrival times then (seconds)
    double basePeriod = 0.0;                // the path's duration then (seconds)
    TimedKeyIndex timedKeys;                // keys with a hold or a pinned duration (drawn as bars, lines)
    std::vector<std::size_t> scratchKeys;   // reused per frame
};

// Least duration a drag leaves to a segment's motion (seconds).
inline constexpr double kMinSegmentSeconds = 0.01;

// x (pixels from the panel's left edge, `width` pixels wide) of time t, and back. width > 0.
double timelineX(const TimelineView& view, double width, double t);
double timelineTime(const TimelineView& view, double width, double x);
// Fit the range to [0, duration] with a margin of 3% on each side (duration <= 0: [-0.1, 1]).
void fitTimeline(TimelineView& view, double duration);
// Zoom by `factor` (> 1: in) about time `anchor`, which stays at its place; the span stays in
// [1e-3, 1e7] seconds. Pan by `dt` seconds (positive: the view moves later in time).
void zoomTimeline(TimelineView& view, double anchor, double factor);
void panTimeline(TimelineView& view, double dt);

// One tick of the time ruler: a major one gets a label.
struct RulerTick {
    double time = 0.0;  // seconds
    bool major = false;
};
// The major tick step (seconds) for `span` seconds over `width` pixels: the least of 1, 2, 5 times
// a power of ten that keeps major ticks >= minPixels apart (1 for a degenerate input).
double rulerStep(double span, double width, double minPixels);
// Ticks over [t0, t1] for a ruler `width` pixels wide: major ones rulerStep apart, 5 minor ones
// per major step. Empty for a degenerate range or width.
std::vector<RulerTick> rulerTicks(double t0, double t1, double width, double minPixels);
// The frame shown at time t at `fps` frames per second (the export's numbering: frame k at k/fps).
long long frameAt(double t, double fps);
// The label of the major tick at time t with major step `step` (seconds, > 0): the time with as
// many decimals as the step has (no exponent, "-0" shown as "0") and its frame at `fps`, e.g.
// "12.5s  f375". Non-finite t or step: "".
std::string rulerLabel(double t, double step, double fps);
// The least distance (pixels) of major ticks over [t0, t1] on a ruler `width` pixels wide such that
// no two labels overlap: at least minPixels, and at least the widest label (rulerLabel, at most `charPixels`
// per character: the width of a digit, the widest character of the editor's font) plus gapPixels. Long timelines (100,000 keys: labels like
// "100000s  f3000000") get fewer, wider-spaced labels instead of overlapping ones.
double rulerLabelPixels(double t0, double t1, double width, double minPixels, double fps, double charPixels,
                        double gapPixels);

// The key whose marker (at arrival time keyTimes[i], non-decreasing) is nearest to x within
// `radius` pixels, the later one on a tie; npos when none. O(log n) reads of the times.
std::size_t hitKey(const TimelineView& view, double width, const KeyTimes& keyTimes, double x, double radius);
// The keys whose arrival times are in [ta, tb] (either order), ascending.
std::vector<std::size_t> keysInTimeRange(const KeyTimes& keyTimes, double ta, double tb);

// A drag of keys in time, as new keys for setKeyframes.
struct Retime {
    double dt = 0.0;                      // the shift applied, after clamping (seconds)
    std::vector<std::size_t> indices;     // keys whose segment gets pinned, ascending (the same for every dt)
    std::vector<campath::Keyframe> keys;  // their new values
};
// Move the arrival times of keys `moved` (ascending, < keys.size()) by `dt` seconds, from the
// arrival times `arrival` (keyframeTime of each key) and the path's `period` (its duration), by
// pinning segment durations (Keyframe::duration; the timing solver then finds the velocities):
// each moved key's segments on both sides are pinned to the motion time between the new times
// (next arrival - this arrival - this key's hold). Plain drag (keepRest false): the keys after the
// last moved key move with it (their segments keep their durations; the path gets longer or
// shorter). keepRest (Alt-drag): every other key keeps its time. Key 1 (index 0) arrives at 0 and
// never moves. dt is clamped so that every changed segment keeps >= kMinSegmentSeconds (order is
// kept); when no shift is possible it is 0 and nothing changes.
Retime retimeKeys(const std::vector<campath::Keyframe>& keys, const std::vector<double>& arrival, double period,
                  bool closed, const std::vector<std::size_t>& moved, double dt, bool keepRest);

}  // namespace app
