#pragma once
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "campath/detail/arc_length_pool.h"
#include "campath/detail/arc_length_table.h"
#include "campath/camera_frame.h"
#include "campath/diagnostic.h"
#include "campath/detail/frame_track.h"
#include "campath/document.h"
#include "campath/detail/hermite_segment.h"
#include "campath/detail/segment_time_index.h"
#include "campath/detail/speed_ramp.h"
#include "campath/detail/view_direction.h"

namespace campath {

// The camera at one moment of the animation.
struct CameraPose {
    glm::dvec3 position{0.0};
    // position + look distance * forward: the interpolated center of interest; in lookAt view
    // mode the look-at curve's point L(u) itself.
    glm::dvec3 lookAt{0.0, 0.0, -1.0};
    CameraFrame frame;
    // Vertical field of view (degrees) and roll (degrees): linear in u per segment in slerp view
    // mode; in smooth and lookAt modes a cubic Hermite in the segment's normalised time tau whose rates at
    // the keys are (x_{i+1} - x_{i-1}) / (T_{i-1} + T_i) (one-sided at an open path's ends, 0 at
    // a hold or where the durations are 0), so they are C1 in time across keys.
    double fov = 60.0;
    double roll = 0.0;
    // Speed of the camera along the path (scene units per second) from the speed profile.
    double speed = 0.0;
    // Segment index and curve parameter u in [0, 1] (segment 0, u 0 for paths of < 2 keys).
    std::size_t segment = 0;
    double u = 0.0;
};

// Baked facts about one segment, for display and the CLI.
struct SegmentInfo {
    double length = 0.0;     // arc length L_i (scene units)
    double duration = 0.0;   // T_i = L_i / m_i (seconds), the motion only; 0 when L_i == 0 or both speeds are 0
    double startTime = 0.0;  // when the camera leaves key i (seconds): its arrival there plus hold
    double hold = 0.0;       // rest at key i before the motion (seconds, >= 0)
    bool pinned = false;     // keyframes[i].duration is set and holds (false in a conflicting run)
    double v0 = 0.0, v1 = 0.0;  // the velocities the ramp uses at its ends, as solved (units/s)
    double viewTurnDegrees = 0.0;  // angle between D_i and D_{i+1}
    bool neverArrives = false;     // both velocities 0 (or a duration over 1e12 s): an error
    bool ambiguousTurn = false;    // Slerp turn of ~180 degrees: a warning
};

// A baked camera path: immutable tables (tangents, arc length, speed ramps, segment times) made
// from a Document, evaluated in O(log n) by the const, allocation-free evaluate(). n keyframes
// give n - 1 segments, or n for a closed path (settings.closed, n >= 2: segment n - 1 runs from
// the last key back to the first); n == 0 is an empty path (evaluate returns a default pose at
// the origin looking down -Z), n == 1 a still camera of duration 0 (closed or not). Time t is
// clamped to [0, duration()]; a closed path's duration() is one period.
// Timing (docs/timing.md): the velocities are solved at bake time from the pinned segment
// durations, holds and the total duration (timing_solve.h); evaluate uses the solved ones.
// Input is sanitised, never trusted: non-finite values count as 0, values are clamped into the
// ranges of keyframe.h, fov into (0, 180); validateDocument() reports such values.
class CameraPath {
public:
    CameraPath() = default;
    explicit CameraPath(const Document& document) { rebuild(document); }

    // Bake everything from scratch: O(n).
    void rebuild(const Document& document);
    // Re-bake after keyframe k (< keyframeCount()) of `document` changed, with the same key count
    // and settings as the last bake: only the segments that depend on key k, their times in the
    // index (O(log n)), and the frame references after k while they change.
    void updateKeyframe(const Document& document, std::size_t k);

    std::size_t keyframeCount() const { return keys_.size(); }
    std::size_t segmentCount() const { return segments_.size(); }
    // Total duration in seconds (0 for fewer than 2 keys).
    double duration() const { return times_.total(); }
    const PathSettings& settings() const { return settings_; }

    // Segment facts; i < segmentCount().
    SegmentInfo segment(std::size_t i) const;
    // When the camera arrives at key i (i < keyframeCount()), before its hold: start_i, and
    // duration() minus the last key's hold for the last key of an open path.
    double keyframeTime(std::size_t i) const;
    // The rest at key i (seconds, >= 0; i < keyframeCount()), as baked.
    double keyframeHold(std::size_t i) const { return keyTiming_[i].hold; }
    // The velocity evaluate uses at key i (units/s, >= 0): the user's, or the one solved for
    // pinned durations, the total duration or a hold (then velocitySolved(i) is true).
    double solvedVelocity(std::size_t i) const { return keys_[i].velocity; }
    bool velocitySolved(std::size_t i) const { return keyTiming_[i].solved; }

    // The pose at time t (seconds).
    CameraPose evaluate(double t) const;
    // Only the position at time t: cheaper than evaluate().
    glm::dvec3 positionAt(double t) const;
    // Speed from the profile at time t (scene units per second); 0 for fewer than 2 keys.
    double speedAt(double t) const;
    // Curve point of segment i at parameter u (for drawing the path geometry).
    glm::dvec3 curvePoint(std::size_t i, double u) const { return segments_[i].curve.position(u); }
    // Hermite tangent T_i of key i, as baked.
    glm::dvec3 keyTangent(std::size_t i) const { return keys_[i].tangent; }

    // Errors (a segment whose camera never arrives, pinned durations that cannot hold: code
    // InfeasibleDuration, addressed to the first conflicting segment and naming all of them; a
    // settings.duration that cannot be reached; settings over the bake budget, then baked with
    // fewer table samples: settings.arcLengthSamples) and warnings (ambiguous view turns), each
    // addressed as "segments[i]" or the setting.
    Diagnostics diagnostics() const;

private:
    struct BakedKey {
        glm::dvec3 position{0.0};
        glm::dvec3 direction{0.0, 0.0, -1.0};  // D_i
        glm::dvec3 tangent{0.0};               // T_i
        double lookDistance = 0.0;
        double velocity = 0.0;  // as solved (what the ramps use)
        double fov = 60.0;
        double roll = 0.0;
    };
    // What the timing solve reads and reports about key i; apart from BakedKey, which evaluate
    // reads (keeps its cache footprint as before).
    struct KeyTiming {
        double userVelocity = 0.0;  // as given (sanitised)
        double hold = 0.0;          // seconds
        bool solved = false;        // BakedKey::velocity != userVelocity
    };
    struct BakedSegment {
        HermiteSegment curve;
        ArcLengthMeasure arc;  // length and jerk of the arc-length table (its breakpoints: tables_.slot(i))
        SpeedRamp ramp;
        ViewCurve view;
        FrameTrack frames;  // right vector along the segment, relative to its entry sign
        double duration = 0.0;
        double inverseDuration = 0.0;  // 1 / duration (0 when the duration is 0)
        double lead = 0.0;  // key i's hold before the motion (seconds)
        bool neverArrives = false;
    };
    // The timing solve's facts about segment i (not read by evaluate).
    struct SegmentTiming {
        double tail = 0.0;    // the last key's hold after the motion (last segment of an open path)
        double pinned = 0.0;  // the pinned duration (seconds), 0 when not pinned
        // On the first segment of a run whose pins conflict: one past its last conflicting
        // segment (the run then uses the user's velocities); else 0.
        std::size_t conflictEnd = 0;
        bool pinFailed = false;  // pinned, in a run that conflicts: the duration follows the velocities
    };

    // Smooth view mode: roll and fov of segment i as cubic Hermite data in tau (seconds folded
    // in: the rates at the ends times the segment's duration).
    struct SmoothRates {
        double roll0 = 0.0, roll1 = 0.0, fov0 = 0.0, fov1 = 0.0;
    };
    // Rate (per second) of key k's roll (or fov when `fov`) for the smooth mode, from the
    // neighbouring keys and segment durations.
    double smoothRate(std::size_t k, bool fov) const;
    // smoothRates_[i] from the keys and the durations of segments i - 1 .. i + 1.
    void bakeSmoothRates(std::size_t i);
    // Bake key i from keys[local] and its neighbours in `keys` (a window of the list, or the
    // whole list when `wrap`: a closed path's neighbours wrap around).
    void bakeKey(const std::vector<Keyframe>& keys, std::size_t local, std::size_t i, bool wrap = false);
    // The key after key i along the path (0 after the last key of a closed path).
    std::size_t nextKey(std::size_t i) const { return i + 1 < keys_.size() ? i + 1 : 0; }
    // Curve, arc length and view of segment i (not its timing or frames). The arc-length table
    // goes to `writer` (a full bake's thread; the slot is set, adopt() follows) or, without one,
    // replaces the segment's table in tables_ (an edit).
    void bakeGeometry(std::size_t i, ArcLengthPool::Writer* writer = nullptr);
    // Ramp, duration and holds of segment i from its keys' solved velocities.
    void bakeTiming(std::size_t i);
    // Velocities of the keys of the runs of pinned segments within [first, last) (whole runs:
    // segments first - 1 and last are not pinned), solved; a conflicting run keeps the user's.
    void solveRuns(std::size_t first, std::size_t last);
    // All timing from the geometry: velocities (runs, holds, total duration), ramps, the index.
    void bakeAllTiming();
    // The frame track of segment i, from the previous segment's exit when key i is vertical.
    void bakeFrames(std::size_t i);
    // Where time t falls: segment, curve parameter u, normalised time tau, and the sign of the
    // level frame at the segment's start (-1 after an odd number of over-the-top passes).
    // withParameter == false leaves u at 0 (skips the arc-length inverse).
    struct Place {
        std::size_t segment = 0;
        double u = 0.0, tau = 0.0;
        double sign = 1.0;
    };
    Place locate(double t, bool withParameter = true) const;
    CameraPose stillPose(std::size_t key) const;

    PathSettings settings_;
    // settings.duration could not be reached (the free velocities keep the user's values).
    bool totalDurationInfeasible_ = false;
    // The OverBudget error of the last rebuild (empty when the document fit the bake budget).
    Diagnostics budget_;
    std::vector<BakedKey> keys_;
    std::vector<KeyTiming> keyTiming_;  // parallel to keys_
    std::vector<glm::dvec3> lookAts_;   // parallel to keys_: the keys' lookAt points B_i (sanitised)
    std::vector<BakedSegment> segments_;
    std::vector<SegmentTiming> segmentTiming_;  // parallel to segments_
    std::vector<SmoothRates> smoothRates_;       // parallel to segments_ in smooth and lookAt modes, else empty
    // The segments' arc-length tables (slot i: segment i's), in a few blocks. The slots are kept
    // apart from segments_ (16 KB for 1,000 segments, stays in cache): locate() prefetches the
    // table before the segment's own cache lines have arrived.
    ArcLengthPool tables_;
    SegmentTimeIndex times_;
};

}  // namespace campath
