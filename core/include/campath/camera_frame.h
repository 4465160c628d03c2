#pragma once
#include <glm/vec3.hpp>

namespace campath {

// An orthonormal right-handed camera frame: the camera looks along `forward`, `up` is the top of
// the image, right = cross(forward, up) of the level frame before roll.
struct CameraFrame {
    glm::dvec3 forward{0.0, 0.0, -1.0};
    glm::dvec3 right{1.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
};

// The level right vector for unit `forward`: normalize(cross(forward, worldUp)), with its sign
// chosen to agree with `reference` (so the frame never flips: a camera that looks up and over
// ends upside down rather than rolling 180 degrees at once). Within ~3 degrees of vertical it is
// blended smoothly into `reference` projected onto the plane normal to forward, so it is defined
// and continuous at the pole. `reference` need not be unit or perpendicular; a zero or parallel
// reference falls back to world +X / -Z.
glm::dvec3 levelRight(const glm::dvec3& forward, const glm::dvec3& reference);

// The frame for unit `forward`, level right from `reference` (see levelRight), then rolled by
// `rollDegrees` about forward by the right-hand rule (up turns towards right: the camera turns
// clockwise as seen from behind it, the image counter-clockwise).
CameraFrame makeFrame(const glm::dvec3& forward, const glm::dvec3& reference, double rollDegrees);

}  // namespace campath
