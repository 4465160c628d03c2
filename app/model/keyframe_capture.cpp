#include "model/keyframe_capture.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "campath/tangents.h"

namespace app {

bool hasSamePose(const campath::Keyframe& key, const glm::dvec3& eye, const glm::dvec3& forward) {
    if (glm::length(key.position - eye) > kSamePosePosition) return false;
    const glm::dvec3 view = key.lookAt - key.position;
    const double distance = glm::length(view);
    if (!(distance > 0.0)) return true;
    const double cosine = glm::dot(view / distance, forward);
    return cosine >= std::cos(kSamePoseDegrees * 3.14159265358979323846 / 180.0);
}

campath::Keyframe captureKeyframe(const glm::dvec3& eye, const glm::dvec3& forward,
                                  std::optional<double> hitDistance, const campath::Keyframe* current) {
    campath::Keyframe k;
    if (current) {
        k = *current;
    } else {
        k.velocity = kFirstKeyVelocity;
        k.tangentLength = kFirstKeyTangentLength;
    }
    double focus = kDefaultLookDistance;
    if (hitDistance && *hitDistance > 0.0) {
        focus = *hitDistance;
    } else if (current && campath::lookDistance(*current) > 0.0) {
        focus = campath::lookDistance(*current);
    }
    k.position = eye;
    k.lookAt = eye + forward * focus;
    return k;
}

}  // namespace app
