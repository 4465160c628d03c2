#include "model/view_navigation.h"

#include <cmath>

namespace app {
namespace {

bool near(std::optional<double> hit) { return hit && *hit > 0.0 && *hit <= kNearHitDistance; }

}  // namespace

glm::dvec3 orbitPivot(const glm::dvec3& eye, const glm::dvec3& ray, std::optional<double> hit,
                      std::optional<glm::dvec3> currentLookAt) {
    if (near(hit)) return eye + ray * *hit;
    if (currentLookAt) return *currentLookAt;
    return eye + ray * 10.0;
}

void dollyCamera(FlyCamera& camera, const glm::dvec3& ray, std::optional<double> hit, double steps) {
    if (steps == 0.0 || !std::isfinite(steps)) return;
    if (near(hit)) {
        // Towards: the remaining distance shrinks by (1 - f) per notch; away: grows by 1 / (1 - f).
        const double remaining = *hit * std::pow(1.0 - kDollyFraction, steps);
        camera.position += ray * (*hit - remaining);
    } else {
        camera.position += ray * (camera.speed * 0.5 * steps);
    }
}

}  // namespace app
