#pragma once
#include <glm/vec3.hpp>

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

}  // namespace campath
