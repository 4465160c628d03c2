#pragma once
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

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
    // position + look distance * forward: the interpolated center of interest.
    glm::dvec3 lookAt{0.0, 0.0, -1.0};
    CameraFrame frame;
    // Vertical field of view (degrees) and roll (degrees), interpolated linearly in u.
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
    double duration = 0.0;   // T_i = L_i / m_i (seconds); 0 when L_i == 0 or both speeds are 0
    double startTime = 0.0;  // start_i (seconds)
    double viewTurnDegrees = 0.0;  // angle between D_i and D_{i+1}
    bool neverArrives = false;     // both velocities 0 (or a duration over 1e12 s): an error
    bool ambiguousTurn = false;    // Slerp turn of ~180 degrees: a warning
};

// A baked camera path: immutable tables (tangents, arc length, speed ramps, segment times) made
// from a Document, evaluated in O(log n) by the const, allocation-free evaluate(). n keyframes
// give n - 1 segments; n == 0 is an empty path (evaluate returns a default pose at the origin
// looking down -Z), n == 1 a still camera of duration 0. Time t is clamped to [0, duration()].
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
    // Start time of key i (i < keyframeCount()): start_i, and duration() for the last key.
    double keyframeTime(std::size_t i) const;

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

    // Errors (a segment whose camera never arrives; settings over the bake budget, then baked
    // with fewer table samples) and warnings (ambiguous view turns), addressed as "segments[i]"
    // or "settings.arcLengthSamples".
    Diagnostics diagnostics() const;

private:
    struct BakedKey {
        glm::dvec3 position{0.0};
        glm::dvec3 direction{0.0, 0.0, -1.0};  // D_i
        glm::dvec3 tangent{0.0};               // T_i
        double lookDistance = 0.0;
        double velocity = 0.0;
        double fov = 60.0;
        double roll = 0.0;
    };
    struct BakedSegment {
        HermiteSegment curve;
        ArcLengthTable arc;
        SpeedRamp ramp;
        ViewCurve view;
        FrameTrack frames;  // right vector along the segment, relative to its entry sign
        double duration = 0.0;
        double inverseDuration = 0.0;  // 1 / duration (0 when the duration is 0)
        bool neverArrives = false;
    };

    // Bake key i from keys[local] and its neighbours in `keys` (a window of the list).
    void bakeKey(const std::vector<Keyframe>& keys, std::size_t local, std::size_t i);
    // Curve, arc length, ramp and view of segment i (not its frames).
    void bakeSegment(std::size_t i);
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
    // The OverBudget error of the last rebuild (empty when the document fit the bake budget).
    Diagnostics budget_;
    std::vector<BakedKey> keys_;
    std::vector<BakedSegment> segments_;
    // segments_[i].arc.memoryHint(), kept apart (16 KB for 1,000 segments, stays in cache): locate()
    // prefetches the table before the segment's own cache lines have arrived.
    std::vector<ArcLengthTable::MemoryHint> tableHints_;
    SegmentTimeIndex times_;
};

}  // namespace campath
