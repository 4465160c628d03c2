#include "campath/camera_frame.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "campath/detail/sin_cos.h"

namespace campath {

CameraFrame makeFrame(const glm::dvec3& forward, const glm::dvec3& right, double rollDegrees) {
    CameraFrame frame;
    frame.forward = forward;
    glm::dvec3 r(1.0, 0.0, 0.0);
    for (const glm::dvec3& candidate : {right, glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 0.0, -1.0)}) {
        const glm::dvec3 p = candidate - glm::dot(candidate, forward) * forward;
        const double len = glm::length(p);
        if (len > 1e-9 * std::max(1.0, glm::length(candidate))) {
            r = p / len;
            break;
        }
    }
    return frameFromUnitRight(forward, r, rollDegrees);
}

CameraFrame frameFromUnitRight(const glm::dvec3& forward, const glm::dvec3& right, double rollDegrees) {
    CameraFrame frame;
    frame.forward = forward;
    glm::dvec3 r = right;
    glm::dvec3 up = glm::cross(r, forward);
    if (rollDegrees != 0.0) {
        // Right-hand rotation about forward: up turns towards right.
        const double a = rollDegrees * (std::numbers::pi / 180.0);
        const SinCos sc = sinCos(a);
        const double c = sc.cos, s = sc.sin;
        const glm::dvec3 rolledRight = r * c - up * s;
        up = up * c + r * s;
        r = rolledRight;
    }
    frame.right = r;
    frame.up = up;
    return frame;
}

}  // namespace campath
