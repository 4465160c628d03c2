#include "campath/camera_frame.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace campath {
namespace {

// |cross(forward, up)| = sine of the angle to vertical. Below kBlendEnd the level right vector
// is blended into the carried reference; below kBlendStart only the reference is used.
constexpr double kBlendStart = 0.01;  // ~0.6 degrees from vertical
constexpr double kBlendEnd = 0.05;    // ~2.9 degrees from vertical

// The reference made perpendicular to forward and unit; fallbacks when it is degenerate.
glm::dvec3 perpendicularReference(const glm::dvec3& forward, const glm::dvec3& reference) {
    for (const glm::dvec3& candidate : {reference, glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 0.0, -1.0)}) {
        const glm::dvec3 p = candidate - glm::dot(candidate, forward) * forward;
        const double len = glm::length(p);
        if (len > 1e-6 * std::max(1.0, glm::length(candidate))) return p / len;
    }
    return glm::dvec3(1.0, 0.0, 0.0);  // unreachable for unit forward
}

}  // namespace

glm::dvec3 levelRight(const glm::dvec3& forward, const glm::dvec3& reference) {
    const glm::dvec3 ref = perpendicularReference(forward, reference);
    // cross(forward, (0, 1, 0)) = (-f.z, 0, f.x)
    const glm::dvec3 level(-forward.z, 0.0, forward.x);
    const double sine = glm::length(level);
    if (sine <= kBlendStart) return ref;
    glm::dvec3 right = level / sine;
    if (glm::dot(right, ref) < 0.0) right = -right;
    if (sine >= kBlendEnd) return right;
    const double x = (sine - kBlendStart) / (kBlendEnd - kBlendStart);
    const double w = x * x * (3.0 - 2.0 * x);  // smoothstep
    return perpendicularReference(forward, w * right + (1.0 - w) * ref);
}

CameraFrame makeFrame(const glm::dvec3& forward, const glm::dvec3& reference, double rollDegrees) {
    CameraFrame frame;
    frame.forward = forward;
    glm::dvec3 right = levelRight(forward, reference);
    glm::dvec3 up = glm::cross(right, forward);
    if (rollDegrees != 0.0) {
        const double r = rollDegrees * (std::numbers::pi / 180.0);
        const double c = std::cos(r), s = std::sin(r);
        // Right-hand rotation about forward: up turns towards right.
        const glm::dvec3 rolledRight = right * c - up * s;
        up = up * c + right * s;
        right = rolledRight;
    }
    frame.right = right;
    frame.up = up;
    return frame;
}

}  // namespace campath
