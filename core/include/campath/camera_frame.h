#pragma once
#include <glm/vec3.hpp>

#include "campath/detail/sin_cos.h"

namespace campath {

// An orthonormal right-handed camera frame: the camera looks along `forward`, `up` is the top of
// the image, right = cross(forward, up).
struct CameraFrame {
    glm::dvec3 forward{0.0, 0.0, -1.0};
    glm::dvec3 right{1.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
};

// The frame for unit `forward` whose right vector (before roll) is `right` made perpendicular to
// forward and unit (world +X, then -Z, when it is zero or parallel to forward), rolled by
// `rollDegrees` about forward by the right-hand rule: up turns towards right (the camera turns
// clockwise as seen from behind it, the image counter-clockwise).
CameraFrame makeFrame(const glm::dvec3& forward, const glm::dvec3& right, double rollDegrees);

// makeFrame for a `right` that is already unit and perpendicular to forward (no projection).
CameraFrame frameFromUnitRight(const glm::dvec3& forward, const glm::dvec3& right, double rollDegrees);

// frameFromUnitRight with the roll given as roll = sinCos(rollDegrees * pi / 180), inline.
inline CameraFrame frameFromUnitRight(const glm::dvec3& forward, const glm::dvec3& right, const SinCos& roll) {
    // up = cross(right, forward); right-hand rotation about forward: up turns towards right.
    const glm::dvec3 up(right.y * forward.z - right.z * forward.y, right.z * forward.x - right.x * forward.z,
                        right.x * forward.y - right.y * forward.x);
    CameraFrame frame;
    frame.forward = forward;
    frame.right = right * roll.cos - up * roll.sin;
    frame.up = up * roll.cos + right * roll.sin;
    return frame;
}

}  // namespace campath
