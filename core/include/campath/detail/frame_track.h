#pragma once
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

#include "campath/detail/view_direction.h"

namespace campath {

// Directions within this sine of straight up or down (10 degrees) form the vertical zone, where
// a level frame (right = cross(forward, up)) spins fast or is undefined.
inline constexpr double kVerticalZoneSine = 0.17364817766693033;

// True when unit d lies in the vertical zone.
bool inVerticalZone(const glm::dvec3& d);

// The unit level right vector normalize(cross(d, world up)) for unit d; for d exactly vertical
// (undefined) world +X.
inline glm::dvec3 levelRight(const glm::dvec3& d) {
    const double len = std::sqrt(d.x * d.x + d.z * d.z);
    if (!(len > 0.0)) return glm::dvec3(1.0, 0.0, 0.0);
    const double inv = 1.0 / len;
    return glm::dvec3(-d.z * inv, 0.0, d.x * inv);
}

// The camera's right vector (before roll) along one segment, relative to the sign the segment
// starts with. Outside the vertical zone it is the level right vector times a sign (+1, or -1
// after the view went up and over: the camera is then upside down but still level). Inside the
// zone the right vector is carried along by parallel transport, and a correction that turns it
// back to level by the zone's exit is spread linearly over the zone: no flip, no NaN, a level
// horizon everywhere outside the zone. Most segments never enter the zone and store nothing.
class FrameTrack {
public:
    FrameTrack() = default;
    // `entryRight`: the right vector at u = 0 in this segment's convention: levelRight(D(0))
    // when D(0) is outside the zone, else the previous segment's exitRight().
    FrameTrack(const ViewCurve& view, const glm::dvec3& entryRight);

    // Unit right vector at u, perpendicular to `forward` (which must be view.at(u)).
    glm::dvec3 rightAt(double u, const glm::dvec3& forward) const;
    // Right vector at u = 1 (for the next segment's entry when that key is in the zone).
    const glm::dvec3& exitRight() const { return exitRight_; }
    // True when the segment ends outside the zone with sign -1: the frame after it is flipped
    // relative to its start.
    bool flips() const { return flips_; }
    // Number of zone passes (0 for almost every segment).
    std::size_t zoneCount() const { return zones_.size(); }
    // True when the segment never enters the zone: rightAt(u, forward) is then
    // levelSign() * levelRight(forward) for every u.
    bool isLevel() const { return zones_.empty(); }
    double levelSign() const { return signAfter_; }

private:
    struct Zone {
        double enter = 0.0, exit = 1.0;     // u interval
        glm::dvec3 enterDirection{0.0};     // D(enter)
        glm::dvec3 enterRight{0.0};         // right at enter (perpendicular to enterDirection)
        double correction = 0.0;            // roll added linearly up to exit (radians)
        double signBefore = 1.0;            // sign of the level frame before enter
    };
    std::vector<Zone> zones_;
    double signAfter_ = 1.0;  // sign of the level frame after the last zone
    glm::dvec3 exitRight_{1.0, 0.0, 0.0};
    bool flips_ = false;
};

}  // namespace campath
